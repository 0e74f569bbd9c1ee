#pragma once
// The speed modifier: a monotone time warp built per period, and the clip resampled along it.
//
// Thesis equation 5: a period's new duration is its old duration / (tempo_factor × the factor
// of its category), so its mean velocity changes by exactly that factor. Inside a period the
// output time spent per source frame is proportional to w = (v / v_mean)^(-sharpness), with v
// the main end effector's body-space speed (clamped to [0.1, 10] × v_mean): sharpness -1 spends
// time in proportion to distance (even velocity, sustained), 0 keeps the captured timing, +1
// lingers where the effector is slow and rushes the peaks (sudden). Sharpness below -1 acts as
// -1.
//
// The output is sampled at the output fps from the (range- and posture-modified) source
// frames (core/pose.hpp sampleLocalPose); root motion is resampled with everything else, so a
// slower walk covers the same ground in more time. The first and last output frames show the
// first and last source frames, so a loop stays a loop.

#include "core/clip.hpp"
#include "emotion/profile.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// `segmentation` tiles `clip`'s frames; output_fps > 0.
[[nodiscard]] TimeWarp buildTimeWarp(const Clip& clip, const HumanoidMapping& mapping,
                                     const Segmentation& segmentation,
                                     const SpeedSettings& settings, double output_fps);

// The clip shown along `warp`: same skeleton and name, fps = warp.output_fps.
[[nodiscard]] Clip resampleClip(const Clip& clip, const TimeWarp& warp);

// The (fractional) output frame that shows source frame `source_frame`: the warp's inverse.
[[nodiscard]] double outputFrameOf(const TimeWarp& warp, double source_frame);

// Periods and contacts moved into output frames (rounded; periods still tile the output).
[[nodiscard]] Segmentation warpSegmentation(const Segmentation& segmentation, const TimeWarp& warp);

} // namespace emotionize
