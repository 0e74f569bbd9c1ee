#include "emotion/profile_parser.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/json_text.hpp"
#include "emotion/closest_match.hpp"
#include "emotion/profile_schema.hpp"

namespace emotionize {
namespace {

using nlohmann::json;

// "a/b" -> "a~1b": JSON pointer escaping, so a key with '/' names itself unambiguously.
std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string describe(const json& value) {
  const std::string text = value.dump();
  return std::string(value.type_name()) + " " +
         (text.size() > 40 ? text.substr(0, 37) + "..." : text);
}

class Parser {
public:
  explicit Parser(std::string displayName) : display_(std::move(displayName)) {
    for (const ProfileKey& key : profileSchema()) {
      // Every proper prefix of a key's path is an object.
      for (size_t slash = key.path.find('/', 1); slash != std::string::npos;
           slash = key.path.find('/', slash + 1)) {
        objects_.insert(key.path.substr(0, slash));
      }
    }
    objects_.insert("");
  }

  Result<EmotionProfile> parse(const json& document) {
    EmotionProfile profile;
    if (Status status = visit(document, "", profile); !status) {
      return status.error();
    }
    for (const ProfileKey& key : profileSchema()) {
      if (key.required && !seen_.contains(key.path)) {
        return fail(key.path, "missing required key");
      }
    }
    return profile;
  }

private:
  Error fail(const std::string& pointer, std::string what) const {
    return Error{display_ + ": " + (pointer.empty() ? "/" : pointer), std::move(what)};
  }

  // The valid keys directly inside the object at `pointer`.
  std::vector<std::string> childKeys(const std::string& pointer) const {
    std::vector<std::string> keys;
    const auto addChild = [&](const std::string& path) {
      if (path.size() > pointer.size() && path.compare(0, pointer.size(), pointer) == 0 &&
          path[pointer.size()] == '/') {
        const std::string rest = path.substr(pointer.size() + 1);
        if (rest.find('/') == std::string::npos &&
            std::find(keys.begin(), keys.end(), rest) == keys.end()) {
          keys.push_back(rest);
        }
      }
    };
    for (const std::string& object : objects_) {
      addChild(object);
    }
    for (const ProfileKey& key : profileSchema()) {
      addChild(key.path);
    }
    return keys;
  }

  Status visit(const json& node, const std::string& pointer, EmotionProfile& profile) {
    if (!node.is_object()) {
      return fail(pointer, "expected an object, got " + describe(node));
    }
    for (const auto& [name, value] : node.items()) {
      const std::string path = pointer + "/" + escapePointerToken(name);
      if (objects_.contains(path)) {
        if (Status status = visit(value, path, profile); !status) {
          return status;
        }
        continue;
      }
      const auto& schema = profileSchema();
      const auto key = std::find_if(schema.begin(), schema.end(),
                                    [&](const ProfileKey& k) { return k.path == path; });
      if (key == schema.end()) {
        std::string what = "unknown key";
        if (const auto suggestion = closestMatch(name, childKeys(pointer))) {
          what += "; did you mean '" + *suggestion + "'?";
        }
        return fail(path, what);
      }
      if (Status status = assign(*key, value, profile); !status) {
        return status;
      }
      seen_.insert(path);
    }
    return {};
  }

  Status assign(const ProfileKey& key, const json& value, EmotionProfile& profile) const {
    switch (key.kind) {
    case KeyKind::text:
      if (!value.is_string()) {
        return fail(key.path, "expected a string, got " + describe(value));
      }
      key.text(profile) = value.get<std::string>();
      return {};
    case KeyKind::boolean:
      if (!value.is_boolean()) {
        return fail(key.path, "expected true or false, got " + describe(value));
      }
      key.flag(profile) = value.get<bool>();
      return {};
    case KeyKind::number: {
      const std::string range = "[" + formatNumber(key.min) + ", " + formatNumber(key.max) + "]";
      if (!value.is_number()) {
        return fail(key.path, "expected a number in " + range + ", got " + describe(value));
      }
      const double number = value.get<double>();
      if (!std::isfinite(number) || number < key.min || number > key.max) {
        return fail(key.path, "expected a number in " + range + ", got " + value.dump());
      }
      key.set(profile, number);
      return {};
    }
    }
    return {};
  }

  std::string display_;
  std::set<std::string> objects_;
  std::set<std::string> seen_;
};

} // namespace

Result<EmotionProfile> parseEmotionProfile(std::string_view json, const std::string& displayName) {
  Result<nlohmann::json> document = parseJson(json, displayName);
  if (!document) {
    return document.error();
  }
  return Parser(displayName).parse(*document);
}

} // namespace emotionize
