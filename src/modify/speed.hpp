#pragma once
// The speed modifier: a monotone time warp built per period, and the clip resampled along it.
//
// Thesis equation 5: a period's new duration is its old duration / (tempo_factor × the factor
// of its category), so its mean velocity changes by exactly that factor. Inside a period the
// acceleration shaping redistributes time: sharpness -1 evens the main end effector's speed
// out (sustained), 0 keeps the captured timing, +1 lingers where it is slow and rushes the
// peaks (sudden); beyond -1 or +1 it acts as -1 or +1.
//
// The warp's rate (source frames per output frame) is continuous, also across period
// boundaries (the warp is C1), and bounded: the pace it integrates (modify/warp_pace.hpp) keeps
// every frame's rate within a factor kRateLimit (1.3) of its period's mean rate (cross-faded
// over a quarter of each period on both sides of a boundary). So the whole body is never
// fast-forwarded through the instants where the effector stops, and the shaping delivers part
// of the evenness or peakiness the sharpness asks for rather than all of it. The pace is linear
// between source frames; each output frame's source frame solves its quadratic integral.
//
// The output is sampled at the output fps from the (range- and posture-modified) source
// frames (core/pose.hpp sampleLocalPose); root motion is resampled with everything else, so a
// slower walk covers the same ground in more time. The first and last output frames show the
// first and last source frames, and a looping clip (Segmentation::loops) has the same rate at both
// ends, so a loop stays a loop.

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
