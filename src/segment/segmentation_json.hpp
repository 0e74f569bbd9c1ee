#pragma once
// The segmentation part of one animation's entry in the report (docs/report.md):
//   "main_effector": {"role": "rightHand", "joint": "Hand_R"}   (joint null when unmapped)
//   "periods": [{"start_frame", "end_frame", "start_s", "end_s", "category",
//                "peak_speed_mps", "path_length_m"}, ...]
//   "foot_contacts": [{"side", "start_frame", "end_frame", "start_s", "end_s"}, ...]
//   "action": {"class": "locomotion" | "gesture", "travel_m", "contact_alternations"}
// Frames index the source clip; times are in the clip's own time base (clip.timeOf), seconds.

#include <string_view>

#include <nlohmann/json.hpp>

#include "core/clip.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

[[nodiscard]] std::string_view periodCategoryName(PeriodCategory category); // "outgoing", ...
[[nodiscard]] std::string_view sideName(Side side);                         // "left", ...

[[nodiscard]] nlohmann::ordered_json segmentationToJson(const Segmentation& segmentation,
                                                        const Clip& clip);

} // namespace emotionize
