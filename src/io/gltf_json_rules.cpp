#include "io/gltf_json_rules.hpp"

#include <cmath>
#include <cstdint>
#include <set>
#include <string_view>

#include "io/gltf_validate.hpp"

namespace emotionize {
namespace {

using nlohmann::json;

constexpr double kMaxIndex = 2147483647.0;
constexpr double kMaxSize = 9007199254740992.0; // 2^53: every integer up to it is a double

// Properties that hold one index or enum (a number wherever they appear in the core schema).
const std::set<std::string_view>& indexKeys() {
  static const std::set<std::string_view> keys = {
      "scene",     "bufferView", "componentType", "sampler",    "node",
      "input",     "output",     "buffer",        "byteStride", "target",
      "index",     "texCoord",   "indices",       "material",   "mode",
      "camera",    "skin",       "mesh",          "skeleton",   "source",
      "magFilter", "minFilter",  "wrapS",         "wrapT",      "inverseBindMatrices"};
  return keys;
}
// Properties that hold a byte offset, length or count.
const std::set<std::string_view>& sizeKeys() {
  static const std::set<std::string_view> keys = {"byteOffset", "byteLength", "count"};
  return keys;
}
// Properties that hold an array of indices.
const std::set<std::string_view>& indexArrayKeys() {
  static const std::set<std::string_view> keys = {"children", "nodes", "joints"};
  return keys;
}

class Checker {
public:
  explicit Checker(const std::string& file) : file_(file) {}

  std::optional<Error> object(const json& value, const std::string& path, bool allIndices) {
    for (const auto& [key, item] : value.items()) {
      if (key == "extras" || key == "extensions") {
        continue;
      }
      const std::string at = path.empty() ? key : path + "." + key;
      if (item.is_number()) {
        const bool size = sizeKeys().count(key) > 0;
        if (allIndices || size || indexKeys().count(key) > 0) {
          if (auto error = integer(item, at, size ? kMaxSize : kMaxIndex)) {
            return error;
          }
        }
      } else if (item.is_array()) {
        if (auto error = array(item, at, indexArrayKeys().count(key) > 0, key == "targets")) {
          return error;
        }
      } else if (item.is_object()) {
        if (auto error = object(item, at, key == "attributes")) {
          return error;
        }
      }
    }
    return std::nullopt;
  }

private:
  std::optional<Error> array(const json& value, const std::string& path, bool indices,
                             bool morphTargets) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      const json& item = value[i];
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (item.is_number() && indices) {
        if (auto error = integer(item, at, kMaxIndex)) {
          return error;
        }
      } else if (item.is_object()) {
        if (auto error = object(item, at, morphTargets)) { // a morph target maps to indices
          return error;
        }
      } else if (item.is_array()) {
        if (auto error = array(item, at, false, false)) {
          return error;
        }
      }
    }
    return std::nullopt;
  }

  std::optional<Error> integer(const json& value, const std::string& path, double limit) const {
    const bool whole = value.is_number_unsigned() ||
                       (value.is_number_integer() && value.get<std::int64_t>() >= 0) ||
                       (value.is_number_float() && value.get<double>() >= 0.0 &&
                        std::floor(value.get<double>()) == value.get<double>());
    if (!whole) {
      return gltfError(file_, path, "expected a non-negative integer, found " + value.dump());
    }
    if (value.get<double>() > limit) {
      return gltfError(file_, path,
                       "expected an integer of at most " +
                           json(static_cast<std::uint64_t>(limit)).dump() + ", found " +
                           value.dump());
    }
    return std::nullopt;
  }

  const std::string& file_;
};

std::optional<Error> checkVersion(const json& document, const std::string& file) {
  const auto asset = document.find("asset");
  if (asset == document.end() || !asset->is_object()) {
    return gltfError(file, "asset", "expected an object with the glTF version (\"2.0\")");
  }
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string()) {
    return gltfError(file, "asset.version", "expected the glTF version as a string (\"2.0\")");
  }
  const std::string text = version->get<std::string>();
  if (text.rfind("2.", 0) != 0 || text.size() < 3 ||
      text.find_first_not_of("0123456789", 2) != std::string::npos) {
    return gltfError(file, "asset.version",
                     "expected glTF version \"2.<minor>\", found \"" + text + "\"");
  }
  return std::nullopt;
}

} // namespace

std::optional<Error> checkGltfJson(const json& document, const std::string& file) {
  if (auto error = checkVersion(document, file)) {
    return error;
  }
  return Checker(file).object(document, "", false);
}

} // namespace emotionize
