#pragma once
// Clips keyed sparser than the time warp needs are resampled before they are mapped and
// segmented. A glTF clip takes its rate from its key spacing, so two keys a second apart make
// a 1 fps clip, and a warp that can only land on whole output frames would round its duration
// (angry's x0.75 becomes x0.5) and its shaping away.
//
// The new rate is the clip's times the smallest whole number that reaches kMinClipFps, so every
// original frame is kept exactly; frames in between interpolate their neighbours as the speed
// modifier resamples (core/pose.hpp sampleLocalPose: linear translations and scales, slerped
// rotations). The outputs keep the dense rate.

#include <optional>

#include "core/clip.hpp"

namespace emotionize {

inline constexpr double kMinClipFps = 30.0;

// The resampled clip, or nothing when `clip` is keyed at kMinClipFps or denser (or has fewer
// than two frames).
[[nodiscard]] std::optional<Clip> densified(const Clip& clip);

} // namespace emotionize
