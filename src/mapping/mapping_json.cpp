#include "mapping/mapping_json.hpp"

#include "core/bounded_file.hpp"
#include "core/json_text.hpp"

namespace emotionize {
namespace {

nlohmann::ordered_json vectorJson(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

std::string roleList() {
  std::string list;
  for (const RoleInfo& info : roleTable()) {
    list += (list.empty() ? "" : ", ") + std::string(info.name);
  }
  return list;
}

} // namespace

std::string_view matchSourceName(MatchSource source) {
  switch (source) {
  case MatchSource::none: return "none";
  case MatchSource::name: return "name";
  case MatchSource::structure: return "structure";
  case MatchSource::user: return "user";
  }
  return "none";
}

nlohmann::ordered_json mappingToJson(const HumanoidMapping& mapping, const Skeleton& skeleton) {
  nlohmann::ordered_json roles = nlohmann::ordered_json::object();
  for (const RoleInfo& info : roleTable()) {
    const RoleAssignment& a = mapping.roles[static_cast<int>(info.role)];
    if (a.joint < 0 || a.joint >= skeleton.size()) {
      continue;
    }
    roles[std::string(info.name)] = {{"joint", skeleton.names[a.joint]},
                                     {"found_by", matchSourceName(a.source)},
                                     {"category", categoryName(info.category)}};
  }
  nlohmann::ordered_json out;
  out["roles"] = roles;
  out["frame"] = {{"up", vectorJson(mapping.frame.up)},
                  {"forward", vectorJson(mapping.frame.forward)},
                  {"right", vectorJson(mapping.frame.right)},
                  {"height_m", mapping.frame.height_m}};
  out["warnings"] = mapping.warnings;
  return out;
}

nlohmann::ordered_json mappingFileJson(const HumanoidMapping& mapping, const Skeleton& skeleton) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const RoleInfo& info : roleTable()) {
    const int joint = mapping.joint(info.role);
    if (joint >= 0 && joint < skeleton.size()) {
      out[std::string(info.name)] = skeleton.names[joint];
    }
  }
  return out;
}

Result<MappingOverrides> overridesFromJson(const nlohmann::json& object, const std::string& where,
                                           const std::string& pointer) {
  if (!object.is_object()) {
    return Error{where + (pointer.empty() ? "" : ": " + pointer),
                 "expected an object from role name to joint name"};
  }
  MappingOverrides overrides;
  overrides.origin = where;
  overrides.pointer = pointer;
  for (const auto& [key, value] : object.items()) {
    const std::string path = where + ": " + pointer + "/" + key;
    const std::optional<Role> role = roleFromName(key);
    if (!role) {
      return Error{path, "unknown role; expected one of " + roleList()};
    }
    if (!value.is_string() || value.get<std::string>().empty()) {
      return Error{path, "expected a joint name (a non-empty string)"};
    }
    overrides.joints[*role] = value.get<std::string>();
  }
  return overrides;
}

Result<nlohmann::json> readJsonFile(const std::filesystem::path& path, std::string_view kind) {
  Result<FileBytes> bytes = readBoundedFile(path, kMaxConfigFileBytes, kind);
  if (!bytes) {
    return bytes.error();
  }
  return parseJson(bytes->text(), path.string());
}

Result<MappingOverrides> readMappingFile(const std::filesystem::path& path) {
  Result<nlohmann::json> json = readJsonFile(path, "a mapping file");
  if (!json) {
    return json.error();
  }
  return overridesFromJson(*json, path.string(), "");
}

} // namespace emotionize
