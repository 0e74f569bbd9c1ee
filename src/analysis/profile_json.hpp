#pragma once
// Writes an emotion profile as the JSON that emotion/profile_parser.hpp reads back: keys in the
// schema's order (emotion/profile_schema.hpp), texts always, numbers and flags only where they
// differ from the identity, numbers rounded to 3 decimals so calibrated files diff cleanly.

#include <string>

#include <nlohmann/json.hpp>

#include "emotion/profile.hpp"

namespace emotionize {

[[nodiscard]] nlohmann::ordered_json profileToJson(const EmotionProfile& profile);

// profileToJson, indented by 2, with a final newline.
[[nodiscard]] std::string formatProfile(const EmotionProfile& profile);

} // namespace emotionize
