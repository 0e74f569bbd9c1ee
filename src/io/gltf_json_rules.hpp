#pragma once
// glTF rules checked on the JSON itself, before tinygltf converts it (tinygltf casts numbers to
// int and size_t without checking, so a child index 1.5 became 1 and 4294967296 became 0):
// - asset.version is "2.<minor>" (glTF 1.0 files are refused, not misread);
// - every integer property of the core schema (indices such as nodes[i].children[k],
//   accessors[i].bufferView, mesh attributes; offsets, lengths, counts and enums) is a
//   non-negative integer: indices and enums at most 2147483647, byte offsets, lengths and
//   counts at most 2^53. `extras` and `extensions` hold anything and are not looked into.
// Errors name the JSON path: "rig.gltf: bufferViews[0].byteOffset: expected a non-negative
// integer, found -16".

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/result.hpp"

namespace emotionize {

[[nodiscard]] std::optional<Error> checkGltfJson(const nlohmann::json& document,
                                                 const std::string& file);

} // namespace emotionize
