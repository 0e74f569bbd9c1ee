#pragma once
// The speed modifier's time warp: for every output frame, the (fractional) source frame whose
// pose it shows. Monotone non-decreasing; source_frame.front() == 0 and source_frame.back() ==
// source frameCount - 1. Later stages (constraints, the report) use it to map source times
// such as foot contacts and period boundaries into output time.

#include <vector>

namespace emotionize {

struct TimeWarp {
  double output_fps = 30.0;
  std::vector<double> source_frame; // one per output frame

  [[nodiscard]] int outputFrameCount() const { return static_cast<int>(source_frame.size()); }
  // The first output frame that shows source frame `frame` or later (for mapping intervals).
  [[nodiscard]] int outputFrameAtOrAfter(double frame) const;
};

} // namespace emotionize
