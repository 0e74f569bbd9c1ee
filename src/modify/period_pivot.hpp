#pragma once
// The pivot the range modifier scales about, frame by frame: the mean of the frame's period,
// cross-faded into the neighbouring period's mean near each boundary so the scaled motion has
// no step where periods meet. Outside the cross-fades (the middle 80% of every period) the
// pivot is exactly the period's mean.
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

// One entry per frame. `periods` tile [0, frameCount - 1].
[[nodiscard]] std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods,
                                                       int frameCount, bool loop);

// Whether the clip ends in the pose it starts in: every joint rotation within 1 degree and
// every non-root translation within 1 mm (root motion may move on, as in a walk cycle).
[[nodiscard]] bool isLoop(const Clip& clip);

} // namespace emotionize
