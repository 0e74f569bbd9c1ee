#include "modify/time_warp.hpp"

#include <algorithm>

namespace emotionize {

int TimeWarp::outputFrameAtOrAfter(double frame) const {
  const auto it = std::lower_bound(source_frame.begin(), source_frame.end(), frame - 1e-9);
  return static_cast<int>(
      std::min(it - source_frame.begin(), static_cast<std::ptrdiff_t>(source_frame.size()) - 1));
}

} // namespace emotionize
