#pragma once
// The mapping as JSON, both ways.
//
// Mapping file (what --map reads and `emotionize map --write-json` writes): one object from role
// name (the VRM names of mapping/humanoid_role.hpp: "hips", "leftUpperArm", ...) to the exact
// joint name in the clip, e.g. {"hips": "Hips", "leftUpperArm": "mixamorig:LeftArm"}. Roles
// left out are mapped automatically. An unknown role, a value that is not a string, or a file
// that is not such an object is an error naming the file and the JSON path ("/leftHnd").
// Whether the joint names exist is checked against the clip by mapHumanoid.
//
// Report form (mappingToJson): {"roles": {"hips": {"joint": "Hips", "found_by": "name",
// "category": "C"}, ...}, "frame": {"up": [x, y, z], "forward": [...], "right": [...],
// "height_m": 1.71}, "warnings": [...]}, roles in Role order, absent roles left out; found_by is
// "name", "structure" or "user".

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/result.hpp"
#include "core/skeleton.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "mapping/joint_mapper.hpp"

namespace emotionize {

[[nodiscard]] nlohmann::ordered_json mappingToJson(const HumanoidMapping& mapping,
                                                   const Skeleton& skeleton);

// Role -> joint name for every mapped role: the mapping file format.
[[nodiscard]] nlohmann::ordered_json mappingFileJson(const HumanoidMapping& mapping,
                                                     const Skeleton& skeleton);

// Reads a mapping object found at `pointer` ("" for a whole file, "/mapping" in a character
// file); errors are located as "<where>: <pointer>/<role>".
[[nodiscard]] Result<MappingOverrides> overridesFromJson(const nlohmann::json& object,
                                                         const std::string& where,
                                                         const std::string& pointer);

[[nodiscard]] Result<MappingOverrides> readMappingFile(const std::filesystem::path& path);

// Parses a whole JSON configuration file (a regular file of at most kMaxConfigFileBytes,
// core/bounded_file.hpp; strict JSON, core/json_text.hpp); `kind` names it in the size error.
[[nodiscard]] Result<nlohmann::json> readJsonFile(const std::filesystem::path& path,
                                                  std::string_view kind);

[[nodiscard]] std::string_view matchSourceName(MatchSource source);

} // namespace emotionize
