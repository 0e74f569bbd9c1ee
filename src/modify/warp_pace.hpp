#pragma once
// The speed modifier's pace: how many output seconds each instant of the source takes, given at
// every source frame (a node) and linear in between, so the time warp built from it
// (modify/speed.hpp) has a continuous rate (source frames per output frame): C1, also where
// periods meet.
//
// The rate at frame k is m(k) · exp(L · tanh((o(k) + shape(k)) / L)), L = ln(kRateLimit):
// - m(k), the mean rate: each period's source duration over its asked duration (source
//   duration / (tempo_factor × its category's factor), thesis equation 5), cross-faded in log
//   over a smoothstep around each boundary (modify/period_pivot.hpp's blend with
//   kRateFadeShare: a fade covers at most a quarter of each period, so the middle half of every
//   period has its own mean rate);
// - shape(k), the shaping: sharpness · ln(v / v_mean), with v the main end effector's
//   body-space speed (smoothed over about 0.1 s) and v_mean its period's mean speed (cross-faded
//   like m), the logarithm saturated smoothly at ±L and the sharpness clamped to [-1, 1]. Sad
//   (sharpness < 0) runs faster where the effector is slow and slower where it is fast, which
//   evens its speed out; angry (> 0) lingers where it is slow and rushes the peaks;
// - o(k), one offset per period (cross-faded like m), solved so that every period lasts exactly
//   its asked duration although the shaping and the fades move time around.
// Limits:
// - no frame's rate is above kRateLimit times m(k), and none below m(k) / kRateLimit except
//   where the step limit below slows it down: the warp never runs the whole body more than 1.3x
//   faster than its period asks, however still the effector stands;
// - the rate r (source seconds per output second) changes by at most kMaxRateChange per output
//   second and kMaxRateStep per output frame (0.18 at 30 fps and below): after the fades and the
//   shaping, which in short periods (a run's 0.2 s steps) would turn faster, the log-rate is
//   lowered where it rises too steeply from a neighbouring frame (the lower envelope of the allowed
//   slopes), so a step is taken by slowing down beforehand, not by rushing on. Between periods m
//   itself changes by at most 1.5 · |ln m_p - ln m_q| / (fade width in frames) in log per source
//   frame (the smoothstep's steepest slope). A period too short to reach its asked duration within
//   the limit keeps the duration closest to it.

// Loops (Segmentation::loops): the last and first periods are neighbours (a fade spans the seam)
// and the effector's speed is taken across the seam, so the rate is the same at both ends.

#include <vector>

#include "core/clip.hpp"
#include "emotion/profile.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

inline constexpr double kRateLimit = 1.3;
inline constexpr double kRateFadeShare = 0.25;
inline constexpr double kMaxRateChange = 5.4; // per output second
inline constexpr double kMaxRateStep = 0.18;  // per output frame

// Output seconds per source frame at every source frame of `clip` (frameCount() entries, all
// > 0 and finite), for an output at output_fps > 0 (the step limit is per output frame);
// `segmentation` tiles the clip, which has at least two frames. The trapezoid
// sum over a period's frames is its asked duration (to 1e-12 relative) wherever the step limit
// leaves it reachable.
[[nodiscard]] std::vector<double> warpPace(const Clip& clip, const HumanoidMapping& mapping,
                                           const Segmentation& segmentation,
                                           const SpeedSettings& settings, double output_fps);

} // namespace emotionize
