#include "emotion/profile_parser.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/json_text.hpp"
#include "emotion/closest_match.hpp"
#include "emotion/profile_schema.hpp"
#include "segment/action_class.hpp"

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
    if (Status status = visit(document, "", "", profile, nullptr); !status) {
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

  // The valid keys directly inside the object at `pointer` of the base (of a section: no
  // texts; at the top of the base: the sections too).
  std::vector<std::string> childKeys(const std::string& pointer, bool inSection) const {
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
      if (!inSection || key.kind != KeyKind::text) {
        addChild(key.path);
      }
    }
    if (!inSection && pointer.empty()) {
      for (const ActionClass action : kActionClasses) {
        keys.emplace_back(actionClassName(action));
      }
    }
    return keys;
  }

  // `pointer` is where `node` is in the document, `base` the same place in the base profile
  // (they differ inside a section, which then receives the values).
  Status visit(const json& node, const std::string& pointer, const std::string& base,
               EmotionProfile& profile, ProfileSection* section) {
    if (!node.is_object()) {
      return fail(pointer, "expected an object, got " + describe(node));
    }
    for (const auto& [name, value] : node.items()) {
      const std::string token = escapePointerToken(name);
      const std::string path = pointer + "/" + token;
      const std::string basePath = base + "/" + token;
      if (section == nullptr && pointer.empty()) {
        if (const std::optional<ActionClass> action = sectionNamed(name)) {
          ProfileSection& target = profile.section(*action);
          target.present = true;
          if (Status status = visit(value, path, "", profile, &target); !status) {
            return status;
          }
          continue;
        }
      }
      if (objects_.contains(basePath)) {
        if (Status status = visit(value, path, basePath, profile, section); !status) {
          return status;
        }
        continue;
      }
      const ProfileKey* key = findProfileKey(basePath);
      if (key == nullptr || (section != nullptr && key->kind == KeyKind::text)) {
        std::string what = "unknown key";
        if (const auto suggestion = closestMatch(name, childKeys(base, section != nullptr))) {
          what += "; did you mean '" + *suggestion + "'?";
        }
        return fail(path, what);
      }
      if (Status status = assign(*key, path, value, profile, section); !status) {
        return status;
      }
      if (section == nullptr) {
        seen_.insert(path);
      }
    }
    return {};
  }

  static std::optional<ActionClass> sectionNamed(const std::string& name) {
    for (const ActionClass action : kActionClasses) {
      if (name == actionClassName(action)) {
        return action;
      }
    }
    return std::nullopt;
  }

  // Checks `value` against `key` (found at `path`) and stores it in the profile, or in the
  // section when there is one.
  Status assign(const ProfileKey& key, const std::string& path, const json& value,
                EmotionProfile& profile, ProfileSection* section) const {
    switch (key.kind) {
    case KeyKind::text:
      if (!value.is_string()) {
        return fail(path, "expected a string, got " + describe(value));
      }
      key.text(profile) = value.get<std::string>();
      return {};
    case KeyKind::boolean:
      if (!value.is_boolean()) {
        return fail(path, "expected true or false, got " + describe(value));
      }
      if (section != nullptr) {
        section->flags[key.path] = value.get<bool>();
      } else {
        key.flag(profile) = value.get<bool>();
      }
      return {};
    case KeyKind::number: {
      const std::string range = "[" + formatNumber(key.min) + ", " + formatNumber(key.max) + "]";
      if (!value.is_number()) {
        return fail(path, "expected a number in " + range + ", got " + describe(value));
      }
      const double number = value.get<double>();
      if (!std::isfinite(number) || number < key.min || number > key.max) {
        return fail(path, "expected a number in " + range + ", got " + value.dump());
      }
      if (section != nullptr) {
        section->numbers[key.path] = number;
      } else {
        key.set(profile, number);
      }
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
