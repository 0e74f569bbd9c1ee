#include "preview/effector_speed.hpp"

#include "segment/effector_signals.hpp"
#include "segment/period_finder.hpp"
#include "segment/signal_filter.hpp"

namespace emotionize {

std::vector<float> effectorSpeed(const Clip& clip, const HumanoidMapping& mapping, int joint) {
  if (joint < 0) {
    return std::vector<float>(static_cast<size_t>(clip.frameCount()), 0.0F);
  }
  const double sigma = periodThresholds(mapping.frame.height_m, clip.fps).smoothing_sigma_frames;
  const std::vector<glm::vec3> smoothed = gaussianSmooth(bodyTrack(clip, mapping, joint), sigma);
  return magnitudes(velocities(smoothed, clip.fps));
}

} // namespace emotionize
