#pragma once
// The canonical clip: the one in-memory form between readers and writers.
//
// Rules (checked by validate()):
// - Uniform sampling: frame k is at time start_time_s + k / fps (computed, never accumulated).
//   fps > 0 and finite. duration = (frameCount - 1) / fps; a single frame has duration 0.
// - frames holds frameCount() * jointCount() local transforms, frame-major:
//   local(k, j) == frames[k * jointCount() + j]. Every joint has a value in every frame
//   (joints without animation hold their rest transform).
// - Local transforms are relative to the joint's parent, in metres, +Y up, right-handed.
// - Rotations are unit quaternions, hemisphere-continuous over time:
//   dot(local(k, j).rotation, local(k + 1, j).rotation) >= 0.
// - Every value is finite.
// start_time_s is kept so a glTF animation whose keys start at 1.5 s is written back at 1.5 s.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/skeleton.hpp"

namespace emotionize {

struct Clip {
  std::string name;
  Skeleton skeleton;
  double fps = 30.0;
  double start_time_s = 0.0;
  std::vector<Transform> frames;

  [[nodiscard]] int jointCount() const { return skeleton.size(); }
  [[nodiscard]] int frameCount() const {
    return jointCount() == 0 ? 0 : static_cast<int>(frames.size() / jointCount());
  }
  [[nodiscard]] double duration() const {
    return frameCount() > 1 ? (frameCount() - 1) / fps : 0.0;
  }
  [[nodiscard]] double timeOf(int frame) const { return start_time_s + frame / fps; }

  [[nodiscard]] Transform& local(int frame, int joint) {
    return frames[static_cast<size_t>(frame) * jointCount() + joint];
  }
  [[nodiscard]] const Transform& local(int frame, int joint) const {
    return frames[static_cast<size_t>(frame) * jointCount() + joint];
  }

  // Resizes to frameCount frames, each filled with the rest pose.
  void resizeFrames(int frameCount);
  // Flips quaternion signs so every joint's rotation track is hemisphere-continuous.
  void makeHemisphereContinuous();
  // The same for the listed joints' tracks only (-1 entries, unmapped roles, are ignored;
  // repeats are harmless): equals the full pass when every other track is already continuous,
  // e.g. after a modifier that changed only these joints of a valid clip.
  void makeHemisphereContinuous(std::span<const int> joints);

  // A message naming the first broken rule (with frame and joint), or nothing when valid.
  [[nodiscard]] std::optional<std::string> validate() const;
};

} // namespace emotionize
