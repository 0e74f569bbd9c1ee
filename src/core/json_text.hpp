#pragma once
// The one way emotionize parses JSON (glTF documents, emotion profiles, mapping and character
// files), strict where nlohmann::json alone is lenient:
// - nesting deeper than kMaxJsonDepth arrays and objects is refused by a scan before parsing,
//   so that nothing recursive downstream (tinygltf's extras, the profile parser) can exhaust
//   the stack: "invalid JSON: nesting deeper than 64 levels at line 1, column 65";
// - a key that appears twice in one object is refused, naming it by JSON pointer (nlohmann
//   keeps the last one silently): "invalid JSON: duplicate key /speed/tempo_factor";
// - syntax errors and numbers that overflow a double are errors, never exceptions:
//   "invalid JSON: parse error at line 3, column 5: ...", "number overflow parsing '1e400'".
// A leading UTF-8 byte order mark is skipped. Errors are located at `where` (the file).
//
// dumpJson is the writing side: names from input files may be any bytes, and JSON holds only
// UTF-8, so text that is not UTF-8 is an Error naming the problem instead of an exception.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/result.hpp"

namespace emotionize {

inline constexpr int kMaxJsonDepth = 64;

[[nodiscard]] Result<nlohmann::json> parseJson(std::string_view text, const std::string& where);

// `json.dump(indent)`; an Error at `where` when a string in it is not valid UTF-8.
[[nodiscard]] Result<std::string> dumpJson(const nlohmann::ordered_json& json, int indent,
                                           const std::string& where);

} // namespace emotionize
