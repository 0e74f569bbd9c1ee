#pragma once
// The pivots the modifiers blend between periods, frame by frame.
//
// periodPivotBlend (the speed modifier's rate fades): the mean of the frame's period,
// cross-faded into the neighbouring period's mean near each boundary so the result has no step
// where periods meet. A fade covers at most `fade_share` of each of its periods, so outside the
// fades the pivot is exactly the period's mean. It leans into the period that swings more:
// centred on the boundary between equal swings, with up to 3/4 of it on the larger side.
//
// pathPivotBlend (the range modifier's pivot, modify/range.hpp): the pivot travels from each
// period's mean to the next one's between their centres, and it progresses with the track's own
// motion (its path, plus a small share of time): where the joint is still the pivot hardly moves,
// where it swings the pivot moves with it. A time-based fade squeezed the pivot's travel (the
// difference of neighbouring means, unscaled) into the few frames at a boundary, where the
// effector turns and the joint is nearly still: the scaled joint then stood still through its
// period and jumped at the boundary (a wave's forearm dropped 16 cm in three frames, a sad bow's
// upper arm turned 680 deg/s against the source's 290).
//
// Loops (Segmentation::loops): when the clip's first and last poses match, the last and first
// periods are neighbours too, so first and last output frames keep matching.

#include <span>
#include <vector>

#include "segment/segmentation.hpp"

namespace emotionize {

// pivot(k) = mix(mean[period_a], mean[period_b], weight).
struct PivotBlend {
  int period_a = 0;
  int period_b = 0;
  float weight = 0.0F;
};

// One entry per frame. `periods` tile [0, frameCount - 1]; `swing` has one amplitude (>= 0)
// per period, in any one unit (equal swings centre every fade on its boundary). `fade_share`
// (in (0, 0.5]) is the most of a period one fade covers.
[[nodiscard]] std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods,
                                                       int frameCount, bool loop,
                                                       const std::vector<double>& swing,
                                                       double fade_share);

// The share of time in the range pivot's progress: each frame step counts its path plus this
// share of the track's mean step, so the pivot still travels (evenly in time) where the track
// does not move at all.
inline constexpr double kPivotTimeShare = 0.25;

// One entry per frame (steps.size() + 1 frames). `periods` tile the frames; steps[k] >= 0 is the
// distance the track covers from frame k to k + 1, in any one unit. The pivot is period p's mean
// at p's centre (half its progress) and blends into p + 1's mean up to p + 1's centre: the weight
// is a smoothstep of the share of the progress between the centres, bent by a power (within
// [1/2, 2]) so that it is 1/2 at the boundary, or as near as that bound allows when one side
// holds most of the progress (a still period next to a swing: 0.84 at a share of 0.87); the
// pivot's velocity is continuous and zero at the centres. Before the first centre
// and after the last the pivot is the first and last period's mean, or for a loop the blend of
// the last into the first across the seam.
[[nodiscard]] std::vector<PivotBlend> pathPivotBlend(const std::vector<Period>& periods,
                                                     std::span<const double> steps, bool loop);

} // namespace emotionize
