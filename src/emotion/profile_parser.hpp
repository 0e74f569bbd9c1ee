#pragma once
// Strict parsing of an emotion profile (JSON). Every key is checked against
// emotion/profile_schema.hpp: an unknown key, a wrong type or a value outside its range is an
// error naming the file and the JSON pointer, and an unknown key suggests the closest valid
// one. Nothing is clamped; missing optional keys keep their identity default.
//
// Error form: Error{where = "sad.json: /range/scale_B",
//                   what  = "expected a number in [0, 4], got 7"}.

#include <string>
#include <string_view>

#include "core/result.hpp"
#include "emotion/profile.hpp"

namespace emotionize {

// `displayName` names the source in errors ("sad.json"). JSON syntax errors give
// "sad.json:3:14".
[[nodiscard]] Result<EmotionProfile> parseEmotionProfile(std::string_view json,
                                                         const std::string& displayName);

} // namespace emotionize
