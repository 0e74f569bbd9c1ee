#include "mapping/character_file.hpp"

#include <cmath>
#include <initializer_list>
#include <string_view>

#include "mapping/mapping_json.hpp"

namespace emotionize {
namespace {

class Reader {
public:
  explicit Reader(std::string where) : where_(std::move(where)) {}

  [[nodiscard]] Error at(const std::string& pointer, const std::string& what) const {
    return {where_ + ": " + (pointer.empty() ? "/" : pointer), what};
  }

  // An object whose keys are all in `known`.
  [[nodiscard]] std::optional<Error> object(const nlohmann::json& value, const std::string& pointer,
                                            std::initializer_list<std::string_view> known) const {
    if (!value.is_object()) {
      return at(pointer, "expected an object");
    }
    for (const auto& [key, item] : value.items()) {
      bool found = false;
      std::string list;
      for (const std::string_view k : known) {
        found = found || k == key;
        list += (list.empty() ? "" : ", ") + std::string(k);
      }
      if (!found) {
        return at(pointer + "/" + key, "unknown key; expected one of " + list);
      }
    }
    return std::nullopt;
  }

  [[nodiscard]] Result<Role> role(const nlohmann::json& value, const std::string& pointer) const {
    if (!value.is_string()) {
      return at(pointer, "expected a role name (a string such as \"rightHand\")");
    }
    if (const std::optional<Role> r = roleFromName(value.get<std::string>())) {
      return *r;
    }
    return at(pointer, "unknown role '" + value.get<std::string>() + "'");
  }

  [[nodiscard]] Result<double> seconds(const nlohmann::json& value,
                                       const std::string& pointer) const {
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0.0) {
      return at(pointer, "expected a time in seconds (a finite number >= 0)");
    }
    return value.get<double>();
  }

  [[nodiscard]] Result<bool> flag(const nlohmann::json& value, const std::string& pointer) const {
    if (!value.is_boolean()) {
      return at(pointer, "expected true or false");
    }
    return value.get<bool>();
  }

  [[nodiscard]] const std::string& where() const { return where_; }

private:
  std::string where_;
};

// JSON Pointer escaping for keys ("a/b" -> "a~1b").
std::string escapeKey(const std::string& key) {
  std::string out;
  for (const char c : key) {
    out += c == '~' ? "~0" : (c == '/' ? "~1" : std::string(1, c));
  }
  return out;
}

Result<EffectorTarget> readTarget(const Reader& r, const nlohmann::json& value,
                                  const std::string& pointer) {
  if (auto bad =
          r.object(value, pointer, {"effector", "source_time_s", "position", "orientation"})) {
    return *bad;
  }
  if (!value.contains("effector") || !value.contains("source_time_s")) {
    return r.at(pointer, "expected \"effector\" and \"source_time_s\"");
  }
  const Result<Role> effector = r.role(value["effector"], pointer + "/effector");
  if (!effector) {
    return effector.error();
  }
  const Result<double> time = r.seconds(value["source_time_s"], pointer + "/source_time_s");
  if (!time) {
    return time.error();
  }
  EffectorTarget target{*effector, *time};
  for (const auto& [key, field] :
       {std::pair{"position", &target.position}, std::pair{"orientation", &target.orientation}}) {
    if (value.contains(key)) {
      const Result<bool> f = r.flag(value[key], pointer + "/" + key);
      if (!f) {
        return f.error();
      }
      *field = *f;
    }
  }
  return target;
}

Result<AnimationSettings> readAnimation(const Reader& r, const nlohmann::json& value,
                                        const std::string& pointer) {
  if (auto bad =
          r.object(value, pointer,
                   {"main_effector", "period_boundaries_s", "effector_targets", "keep_path"})) {
    return *bad;
  }
  AnimationSettings settings;
  if (value.contains("main_effector")) {
    const Result<Role> role = r.role(value["main_effector"], pointer + "/main_effector");
    if (!role) {
      return role.error();
    }
    settings.main_effector = *role;
  }
  if (value.contains("period_boundaries_s")) {
    const nlohmann::json& list = value["period_boundaries_s"];
    const std::string listPointer = pointer + "/period_boundaries_s";
    if (!list.is_array()) {
      return r.at(listPointer, "expected an array of times in seconds");
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string itemPointer = listPointer + "/" + std::to_string(i);
      const Result<double> t = r.seconds(list[i], itemPointer);
      if (!t) {
        return t.error();
      }
      if (!settings.period_boundaries_s.empty() && *t <= settings.period_boundaries_s.back()) {
        return r.at(itemPointer, "period boundaries must increase");
      }
      settings.period_boundaries_s.push_back(*t);
    }
  }
  if (value.contains("keep_path")) {
    const Result<bool> keep = r.flag(value["keep_path"], pointer + "/keep_path");
    if (!keep) {
      return keep.error();
    }
    settings.keep_path = *keep;
  }
  if (value.contains("effector_targets")) {
    const nlohmann::json& list = value["effector_targets"];
    const std::string listPointer = pointer + "/effector_targets";
    if (!list.is_array()) {
      return r.at(listPointer, "expected an array of effector targets");
    }
    for (size_t i = 0; i < list.size(); ++i) {
      Result<EffectorTarget> target = readTarget(r, list[i], listPointer + "/" + std::to_string(i));
      if (!target) {
        return target.error();
      }
      settings.effector_targets.push_back(*target);
    }
  }
  return settings;
}

} // namespace

Result<CharacterFile> characterFileFromJson(const nlohmann::json& json, const std::string& where) {
  const Reader r(where);
  if (auto bad = r.object(json, "", {"mapping", "animations"})) {
    return *bad;
  }
  CharacterFile file;
  if (json.contains("mapping")) {
    Result<MappingOverrides> mapping = overridesFromJson(json["mapping"], where, "/mapping");
    if (!mapping) {
      return mapping.error();
    }
    file.mapping = std::move(*mapping);
  }
  if (file.mapping.origin.empty()) {
    file.mapping.origin = where;
  }
  if (json.contains("animations")) {
    const nlohmann::json& animations = json["animations"];
    if (!animations.is_object()) {
      return r.at("/animations", "expected an object from animation name (or \"*\") to settings");
    }
    for (const auto& [name, value] : animations.items()) {
      Result<AnimationSettings> settings =
          readAnimation(r, value, "/animations/" + escapeKey(name));
      if (!settings) {
        return settings.error();
      }
      file.animations[name] = std::move(*settings);
    }
  }
  return file;
}

Result<CharacterFile> readCharacterFile(const std::filesystem::path& path) {
  Result<nlohmann::json> json = readJsonFile(path, "a character file");
  if (!json) {
    return json.error();
  }
  return characterFileFromJson(*json, path.string());
}

Result<CharacterFile> readCharacterAndMap(const std::filesystem::path& characterFile,
                                          const std::filesystem::path& mapFile) {
  CharacterFile character;
  if (!characterFile.empty()) {
    Result<CharacterFile> read = readCharacterFile(characterFile);
    if (!read) {
      return read.error();
    }
    character = std::move(*read);
  }
  if (!mapFile.empty()) {
    Result<MappingOverrides> mapping = readMappingFile(mapFile);
    if (!mapping) {
      return mapping.error();
    }
    character.mapping = std::move(*mapping);
  }
  return character;
}

AnimationSettings settingsFor(const CharacterFile& character, const std::string& animation) {
  AnimationSettings merged;
  // The animation's own entry comes second, so it wins over "*".
  for (const std::string& key : {std::string("*"), animation}) {
    const auto found = character.animations.find(key);
    if (found == character.animations.end()) {
      continue;
    }
    const AnimationSettings& entry = found->second;
    if (entry.main_effector) {
      merged.main_effector = entry.main_effector;
    }
    if (!entry.period_boundaries_s.empty()) {
      merged.period_boundaries_s = entry.period_boundaries_s;
    }
    if (!entry.effector_targets.empty()) {
      merged.effector_targets = entry.effector_targets;
    }
    if (entry.keep_path) {
      merged.keep_path = entry.keep_path;
    }
  }
  return merged;
}

} // namespace emotionize
