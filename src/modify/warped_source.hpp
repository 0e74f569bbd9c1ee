#pragma once
// The source clip as the time warp shows it: for output frame k, the source pose at the
// (fractional) source frame warp.source_frame[k], interpolated like the speed modifier
// resamples (core/pose.hpp sampleLocalPose). This is "where the time-warped source put" the
// joints the constraint pass holds feet and effectors to.
//
// Only the joints asked for (and their ancestors, which forward kinematics needs) are sampled;
// reading any other joint is a programming error and throws std::logic_error.
// Space: local() is a local transform (as in a Clip), model() a model-space transform.

#include <span>
#include <vector>

#include "core/clip.hpp"
#include "core/joint_subset.hpp"
#include "modify/time_warp.hpp"

namespace emotionize {

class WarpedSource {
public:
  // `joints` may hold -1 (an unmapped role), which is ignored.
  WarpedSource(const Clip& source, const TimeWarp& warp, std::span<const int> joints);

  [[nodiscard]] int frameCount() const { return frame_count_; }
  [[nodiscard]] const Transform& local(int frame, int joint) const;
  [[nodiscard]] const Transform& model(int frame, int joint) const;

private:
  [[nodiscard]] size_t index(int frame, int joint) const;

  JointSubset joints_;
  int frame_count_ = 0;
  std::vector<Transform> local_; // [frame * joints_.size() + column]
  std::vector<Transform> model_; // the same layout
};

} // namespace emotionize
