#include "segment/segment_settings.hpp"

namespace emotionize {

SegmentOptions segmentOptionsFor(const AnimationSettings& settings) {
  SegmentOptions options;
  options.main_effector = settings.main_effector;
  options.boundaries_s = settings.period_boundaries_s;
  return options;
}

} // namespace emotionize
