#include "modify/period_pivot.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace emotionize {
namespace {

float smoothstep(double t) {
  const double c = std::clamp(t, 0.0, 1.0);
  return static_cast<float>(c * c * (3.0 - 2.0 * c));
}

// How far the cross-fade between periods of swings `a` and `b` moves from the boundary towards
// `b`, in half-widths: from 0 for equal swings to 1/2 when one side is still, so at most 3/4 of
// it lies in the period that swings more. Farther (wholly inside it) would pin that period's
// boundary frames to the neighbours' pivots, and its swing would then shrink only from the
// inside, moving the middle of its range (the posture measure) instead of its ends.
double fadeShift(double a, double b) {
  return a + b > 0.0 ? 0.5 * (b - a) / (a + b) : 0.0;
}

// Cross-fades from period `a` into `b` over half-width `half` frames around `centre` (a frame,
// possibly outside the clip for the loop seam).
void fade(std::vector<PivotBlend>& blend, int a, int b, double centre, double half) {
  if (half <= 0.0) {
    return;
  }
  const int frameCount = static_cast<int>(blend.size());
  const int first = std::max(0, static_cast<int>(std::ceil(centre - half)));
  const int last = std::min(frameCount - 1, static_cast<int>(std::floor(centre + half)));
  for (int k = first; k <= last; ++k) {
    if (std::abs(k - centre) < half) {
      blend[k] = {a, b, smoothstep((k - centre + half) / (2.0 * half))};
    }
  }
}

} // namespace

std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods, int frameCount,
                                         bool loop, const std::vector<double>& swing,
                                         double fade_share) {
  std::vector<PivotBlend> blend(static_cast<size_t>(std::max(frameCount, 0)));
  const int count = static_cast<int>(periods.size());
  for (int i = 0; i < count; ++i) {
    const int end = std::min(periods[i].end_frame, frameCount - 1);
    for (int k = std::max(periods[i].start_frame, 0); k <= end; ++k) {
      blend[k] = {i, i, 0.0F};
    }
  }
  const auto length = [&](int i) {
    return static_cast<double>(periods[i].end_frame - periods[i].start_frame);
  };
  // The fade from period a into b around each of `boundaries`.
  const auto between = [&](int a, int b, std::initializer_list<double> boundaries) {
    // Each period's part of the fade, (1 -+ s) half-widths, stays within fade_share of it.
    const double s = fadeShift(swing[a], swing[b]);
    const double half = fade_share * std::min(length(a) / (1.0 - s), length(b) / (1.0 + s));
    const double shift = half * s;
    for (const double boundary : boundaries) {
      fade(blend, a, b, boundary + shift, half);
    }
  };
  for (int i = 0; i + 1 < count; ++i) {
    between(i, i + 1, {static_cast<double>(periods[i].end_frame)});
  }
  if (loop && count > 1) {
    between(count - 1, 0, {0.0, static_cast<double>(frameCount - 1)});
  }
  return blend;
}

} // namespace emotionize
