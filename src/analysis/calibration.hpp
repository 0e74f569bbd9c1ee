#pragma once
// Fits an emotion profile to a measured style change.
//
// The modifiers interact (scaling the range shortens the end effector's path, so its speed
// ratio is not the tempo factor; a spine offset also tilts the head), so parameters are not
// read off the change directly. Instead: start from the direct estimate, apply the profile to
// the neutral take (emotion chain, no constraints: they do not change what is measured), measure
// neutral -> output, and correct each parameter towards the target — ratios multiplicatively,
// angles additively, acceleration sharpness by the log of the peakiness error — until every
// quantity is within tolerance or the iterations run out. Parameters stay inside the profile
// schema's ranges (emotion/profile_schema.hpp); a parameter at its limit is reported, not
// exceeded.
//
// Calibrated quantities (analysis/style_change.hpp) and their parameters:
//   tempo -> /speed/tempo_factor, outgoing_vs_incoming -> /speed/outgoing_factor (incoming
//   stays 1: tempo carries the common part), peakiness -> /speed/acceleration_sharpness,
//   range_A/B/C -> /range/scale_A/B/C, bounce -> /range/bounce_scale,
//   spine_pitch_deg -> /posture/spine/pitch_deg, head_pitch_deg -> /posture/head/pitch_deg.
// Everything else keeps its value in `start` (neutral identity by default): per-role range,
// rolls and yaws, shoulders and arms are not fitted (a general profile should not carry one
// take's asymmetries).

#include <vector>

#include "analysis/style_change.hpp"
#include "analysis/take.hpp"
#include "core/result.hpp"
#include "emotion/profile.hpp"

namespace emotionize {

struct CalibrationOptions {
  int max_iterations = 8;
  double ratio_tolerance = 0.02; // relative
  double angle_tolerance_deg = 0.5;
};

struct CalibrationResult {
  EmotionProfile profile;
  StyleChange achieved; // neutral -> profile applied to neutral
  int iterations = 0;
  bool converged = false;
  std::vector<std::string> at_limit; // parameter paths clamped to the schema's range
};

[[nodiscard]] Result<CalibrationResult> calibrateProfile(const Take& neutral,
                                                         const StyleChange& target,
                                                         const EmotionProfile& start,
                                                         const CalibrationOptions& options = {});

// Applies `profile` to `neutral` and measures the change it makes.
[[nodiscard]] Result<StyleChange> styleChangeOf(const Take& neutral, const EmotionProfile& profile);

// Per number key of the profile schema, the median of the profiles that set it (an even count
// takes the mean of the middle two); texts and flags come from `base`.
[[nodiscard]] EmotionProfile medianProfile(const std::vector<EmotionProfile>& profiles,
                                           const EmotionProfile& base);

} // namespace emotionize
