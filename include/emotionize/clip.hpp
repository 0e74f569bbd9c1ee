#pragma once
// emotionize public API: an animation as plain data, for a host that holds its clips in memory
// (an engine, an editor) or wants to look at what the library made.
//
// Space and units: local transforms (each joint relative to its parent), metres, +Y up,
// right-handed, the character facing +Z; rotations are unit quaternions stored x, y, z, w
// (glTF's order). Sampling is uniform: frame k is at start_time_s + k / fps.
//
// Validity (checked by Motion::fromClips, motion.hpp, with a message naming the first broken
// rule): joints are listed parents first (parent < own index, -1 for a root), names are unique,
// fps is positive and finite, frames holds frameCount() * joints.size() transforms frame-major
// (frames[k * joints.size() + j] is joint j in frame k), every value is finite and every
// rotation has unit length. Rotations need not be hemisphere-continuous: the library flips signs
// where a track changes hemisphere.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace emotionize::api {

struct Transform {
  std::array<float, 3> translation{0.0F, 0.0F, 0.0F};    // metres
  std::array<float, 4> rotation{0.0F, 0.0F, 0.0F, 1.0F}; // unit quaternion x, y, z, w
  std::array<float, 3> scale{1.0F, 1.0F, 1.0F};
};

struct Joint {
  std::string name;
  int parent = -1; // index of the parent joint (lower than this joint's), -1 for a root
  Transform rest;  // the rest (bind) pose, local
};

struct ClipData {
  std::string name;          // the animation's name ("" = named after the motion)
  std::vector<Joint> joints; // parents first
  double fps = 30.0;
  double start_time_s = 0.0;
  std::vector<Transform> frames; // frame-major, frameCount() * joints.size()

  [[nodiscard]] std::size_t frameCount() const {
    return joints.empty() ? 0 : frames.size() / joints.size();
  }
  [[nodiscard]] const Transform& local(std::size_t frame, std::size_t joint) const {
    return frames[frame * joints.size() + joint];
  }
  [[nodiscard]] Transform& local(std::size_t frame, std::size_t joint) {
    return frames[frame * joints.size() + joint];
  }
};

} // namespace emotionize::api
