#pragma once
// The "quality" member of one emotion's report entry (docs/report.md, schema
// docs/report.schema.json #/$defs/quality): a MotionQuality (quality/motion_quality.hpp) and its
// breaches (quality/limits.hpp) as JSON. The one place the measurement is serialised.
//
//   {"breaches": [{"check", "joint", "time_s", "value", "limit"}],
//    "joints": {"<role>": {"speed": <peak>, "acceleration": <peak>}},
//    "hips_horizontal_speed": <peak> (m/s, when the hips are mapped),
//    "hinges": {"<role>": {"source_min_deg", "source_max_deg", "output_min_deg",
//                          "output_max_deg", "output_min_s", "beyond_deg"}},
//    "knee_turn": {"left"|"right": {"source_max_deg", "output_max_deg", "output_s"}},
//    "penetration": {"depth_cm", "joint", "output_s"},
//    "slide": {"contacts", "worst": {"side", "source_start_frame", "output_start_s",
//                                    "source_cm", "output_cm", "excess_cm"} (when contacts > 0)},
//    "warp_rate": {"min", "max", "max_jump", "max_jump_s"},
//    "loop": {"source_loops", "source_seam_cm", "output_seam_cm", "output_worst_joint"}}
// <peak> = {"source_peak", "output_peak", "speed_up", "relative_peak", "output_peak_s"}, units of
// the rate (deg/s, deg/s^2, m/s); speed_up = output mean / source mean (null when the source's
// mean is 0). Times are output times (s), frames source frames.

#include <nlohmann/json.hpp>

#include "quality/motion_quality.hpp"

namespace emotionize {

[[nodiscard]] nlohmann::ordered_json qualityToJson(const MotionQuality& quality);

} // namespace emotionize
