#pragma once
// The pivot the range modifier scales about, frame by frame: the mean of the frame's period,
// cross-faded into the neighbouring period's mean near each boundary so the scaled motion has
// no step where periods meet. A fade covers at most 10% of each of its periods, so outside the
// fades (at least the middle 80% of every period) the pivot is exactly the period's mean.
//
// A fade adds the pivot's travel to the motion, which counts as swing in the period it lies in
// (modify/period_factor.hpp). So it leans into the period that swings more: centred on the
// boundary between equal swings, with up to 3/4 of it on the larger side (a gesture's raise
// next to its hold, a step next to a short remainder).
//
// Loops: when the clip's first and last poses match, the last and first periods are
// neighbours too, so first and last output frames keep matching.

#include <vector>

#include "core/clip.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// pivot(k) = mix(mean[period_a], mean[period_b], weight).
struct PivotBlend {
  int period_a = 0;
  int period_b = 0;
  float weight = 0.0F;
};

// One entry per frame. `periods` tile [0, frameCount - 1]; `swing` has one amplitude (>= 0)
// per period, in any one unit.
[[nodiscard]] std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods,
                                                       int frameCount, bool loop,
                                                       const std::vector<double>& swing);

// Whether the clip ends in the pose it starts in: every joint rotation within 1 degree and
// every non-root translation within 1 mm (root motion may move on, as in a walk cycle).
[[nodiscard]] bool isLoop(const Clip& clip);

} // namespace emotionize
