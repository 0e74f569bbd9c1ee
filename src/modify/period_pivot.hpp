#pragma once
// The pivot the range modifier scales about, frame by frame: the mean of the frame's period,
// cross-faded into the neighbouring period's mean near each boundary so the scaled motion has
// no step where periods meet. A fade covers at most 10% of each of its periods (kPivotFadeShare),
// so outside the fades (at least the middle 80% of every period) the pivot is exactly the period's
// mean.
//
// A fade adds the pivot's travel to the motion, which counts as swing in the period it lies in
// (modify/period_factor.hpp). So it leans into the period that swings more: centred on the
// boundary between equal swings, with up to 3/4 of it on the larger side (a gesture's raise
// next to its hold, a step next to a short remainder).
//
// Loops (Segmentation::loops): when the clip's first and last poses match, the last and first
// periods are neighbours too, so first and last output frames keep matching.

#include <vector>

#include "segment/segmentation.hpp"

namespace emotionize {

// pivot(k) = mix(mean[period_a], mean[period_b], weight).
struct PivotBlend {
  int period_a = 0;
  int period_b = 0;
  float weight = 0.0F;
};

// The most of a period one of the range pivot's cross-fades covers, as a share of its length.
inline constexpr double kPivotFadeShare = 0.1;

// One entry per frame. `periods` tile [0, frameCount - 1]; `swing` has one amplitude (>= 0)
// per period, in any one unit (equal swings centre every fade on its boundary). `fade_share`
// (in (0, 0.5]) is the most of a period one fade covers; the speed modifier's rate fades use
// wider ones than the range pivot.
[[nodiscard]] std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods,
                                                       int frameCount, bool loop,
                                                       const std::vector<double>& swing,
                                                       double fade_share = kPivotFadeShare);

} // namespace emotionize
