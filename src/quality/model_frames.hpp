#pragma once
// Model-space transforms of a few joints at every frame of a clip, computed once (forward
// kinematics over the joints and their ancestors only): what the quality checks read.

#include <span>
#include <vector>

#include "core/clip.hpp"
#include "core/joint_subset.hpp"

namespace emotionize {

class ModelFrames {
public:
  // `joints` may hold -1 (an unmapped role), which is ignored.
  ModelFrames(const Clip& clip, std::span<const int> joints);

  [[nodiscard]] int frameCount() const { return frame_count_; }
  // Reading a joint that was not asked for (nor is an ancestor of one) throws std::logic_error.
  [[nodiscard]] const Transform& at(int frame, int joint) const;
  [[nodiscard]] const glm::vec3& position(int frame, int joint) const {
    return at(frame, joint).translation;
  }

private:
  JointSubset joints_;
  int frame_count_ = 0;
  std::vector<Transform> model_; // [frame * joints_.size() + column]
};

} // namespace emotionize
