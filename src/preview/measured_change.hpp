#pragma once
// Reads MeasuredChange (preview/preview_input.hpp) from a variant's report section "measured"
// (emotion/measure.hpp compareMeasurements; docs/report.md): tempo.ratio,
// tempo.effector_speed.ratio, range.{A,B,C}.ratio, posture.{head,spine}_pitch_deg.change.
// Missing or non-numeric values read as unset ratios and zero changes, so a report from a run
// that measured less still previews.

#include <nlohmann/json.hpp>

#include "preview/preview_input.hpp"

namespace emotionize {

[[nodiscard]] MeasuredChange measuredChangeFrom(const nlohmann::ordered_json& measured);

} // namespace emotionize
