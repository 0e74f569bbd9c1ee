#include "segment/segmentation.hpp"

#include <string>

namespace emotionize {

Status checkTiling(const Segmentation& segmentation, int frameCount) {
  const auto& periods = segmentation.periods;
  if (periods.empty()) {
    return Error{"segmentation", "no periods; expected periods tiling the clip's " +
                                     std::to_string(frameCount) + " frames"};
  }
  int expectedStart = 0;
  for (size_t i = 0; i < periods.size(); ++i) {
    const Period& p = periods[i];
    if (p.start_frame != expectedStart || p.end_frame < p.start_frame ||
        (p.end_frame == p.start_frame && frameCount > 1)) {
      return Error{"segmentation: periods[" + std::to_string(i) + "]",
                   "frames " + std::to_string(p.start_frame) + ".." + std::to_string(p.end_frame) +
                       " do not continue the tiling at frame " + std::to_string(expectedStart)};
    }
    expectedStart = p.end_frame;
  }
  if (expectedStart != frameCount - 1) {
    return Error{"segmentation", "periods end at frame " + std::to_string(expectedStart) +
                                     ", expected the clip's last frame " +
                                     std::to_string(frameCount - 1)};
  }
  return {};
}

bool periodsWithin(const Segmentation& segmentation, int frameCount) {
  int expectedStart = 0;
  for (const Period& p : segmentation.periods) {
    if (p.start_frame != expectedStart || p.end_frame < p.start_frame ||
        p.end_frame >= frameCount) {
      return false;
    }
    expectedStart = p.end_frame;
  }
  return true;
}

} // namespace emotionize
