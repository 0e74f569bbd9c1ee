#include "modify/hold_window.hpp"

#include <algorithm>

namespace emotionize {

OutputInterval outputFramesOf(double first_source, double last_source, const TimeWarp& warp) {
  if (warp.source_frame.empty() || last_source < first_source) {
    return {};
  }
  OutputInterval out{warp.outputFrameAtOrAfter(first_source),
                     warp.outputFrameAtOrAfter(last_source)};
  // outputFrameAtOrAfter may land past the interval (or clamp to the last frame before it).
  if (warp.source_frame[out.last] > last_source + 1e-6) {
    --out.last;
  }
  if (warp.source_frame[out.first] < first_source - 1e-6 ||
      warp.source_frame[out.first] > last_source + 1e-6) {
    return {};
  }
  return out;
}

float holdWeight(int frame, const OutputInterval& interval, int blend_frames) {
  if (interval.empty()) {
    return 0.0F;
  }
  const int distance = frame < interval.first  ? interval.first - frame
                       : frame > interval.last ? frame - interval.last
                                               : 0;
  if (distance > blend_frames) {
    return 0.0F;
  }
  const float x =
      static_cast<float>(blend_frames + 1 - distance) / static_cast<float>(blend_frames + 1);
  return x * x * (3.0F - 2.0F * x);
}

} // namespace emotionize
