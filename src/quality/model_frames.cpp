#include "quality/model_frames.hpp"

#include <stdexcept>
#include <string>

#include "core/pose.hpp"

namespace emotionize {

ModelFrames::ModelFrames(const Clip& clip, std::span<const int> joints)
    : joints_(clip.skeleton, joints), frame_count_(clip.frameCount()) {
  const auto columns = static_cast<size_t>(joints_.size());
  model_.resize(static_cast<size_t>(frame_count_) * columns);
  std::vector<Transform> scratch;
  for (int k = 0; k < frame_count_; ++k) {
    localToModel(clip.skeleton, framePose(clip, k), joints_, scratch);
    for (size_t c = 0; c < columns; ++c) {
      model_[k * columns + c] = scratch[joints_.joints()[c]];
    }
  }
}

const Transform& ModelFrames::at(int frame, int joint) const {
  const int column = joint >= 0 ? joints_.column(joint) : -1;
  if (column < 0 || frame < 0 || frame >= frame_count_) {
    throw std::logic_error("ModelFrames: joint " + std::to_string(joint) + " at frame " +
                           std::to_string(frame) + " was not computed");
  }
  return model_[static_cast<size_t>(frame) * joints_.size() + column];
}

} // namespace emotionize
