#pragma once
// The report's JSON for the typed results of the stages (docs/report.md): one emotion's entry
// (what the modifier chain did, measured, and what the constraint pass did). Every number the
// report gives at fixed decimals is rounded here, and only here; formatReport then prints
// every number to 6 significant digits (pipeline/report.hpp).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/perceptual_change.hpp"
#include "emotion/measure.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "quality/motion_quality.hpp"

namespace emotionize {

// An emotion's entry: "output" (`output`, a file name beside the report), "animation" (the
// variant's animation name in it), then profile,
// intensity, domains, fps and duration before/after, periods, measured, and constraints when
// the pass ran (`constraints` is unset with --no-constraints), then quality when measured
// (pipeline/quality_json.hpp), then perceptual (perceptualToJson).
[[nodiscard]] nlohmann::ordered_json
emotionToJson(const std::string& output, const std::string& animation,
              const EmotionSummary& summary, const std::optional<ConstraintResult>& constraints,
              const std::optional<MotionQuality>& quality, const FeatureVector& perceptual);

// "perceptual": per feature of analysis/perceptual_change.hpp, {change, scaled}: the source ->
// output change in the feature's unit and divided by the feature's scale.
[[nodiscard]] nlohmann::ordered_json perceptualToJson(const FeatureVector& change);

// "measured": {tempo, range, posture}: before, after and their ratio (tempo, range; null over
// a zero) or difference (posture angles).
[[nodiscard]] nlohmann::ordered_json measuredToJson(const ClipMeasurements& before,
                                                    const ClipMeasurements& after);

// "constraints": enabled, then skipped, or blend_frames, effector_targets, contact_count,
// mean_drift_cm, hips_path_m, contacts.
[[nodiscard]] nlohmann::ordered_json constraintsToJson(const ConstraintResult& result);

} // namespace emotionize
