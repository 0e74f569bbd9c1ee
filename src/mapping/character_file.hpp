#pragma once
// The character file, after the thesis's character configuration: the joint mapping plus
// settings per animation that later stages use (main end effector, period boundaries, effector
// targets). Strict: every key is known, every value has the expected type, else an error naming
// the file and the JSON path ("hero.json: /animations/Walk/main_efector: unknown key; ...").
//
// {
//   "mapping": {"hips": "Hips", "leftHand": "hand_L"},          // as a --map file, optional
//   "animations": {                                             // optional
//     "*":    {"main_effector": "rightHand"},                   // "*": defaults for every clip
//     "Walk": {"period_boundaries_s": [0.5, 1.1, 1.6],          // seconds, increasing, >= 0
//              "effector_targets": [{"effector": "rightHand", "source_time_s": 1.2,
//                                    "position": true, "orientation": false}]}
//   }
// }
// Roles are the VRM names of mapping/humanoid_role.hpp. Times are in the source clip's time
// base, in seconds. "position" defaults to true, "orientation" to false.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.hpp"
#include "mapping/joint_mapper.hpp"

namespace emotionize {

struct EffectorTarget {
  Role effector;
  double source_time_s;
  bool position = true;
  bool orientation = false;
};

struct AnimationSettings {
  std::optional<Role> main_effector;
  std::vector<double> period_boundaries_s;
  std::vector<EffectorTarget> effector_targets;
};

struct CharacterFile {
  MappingOverrides mapping;
  std::map<std::string, AnimationSettings> animations; // key: animation name, "*" = all
};

[[nodiscard]] Result<CharacterFile> readCharacterFile(const std::filesystem::path& path);
// The same from parsed JSON; `where` names the source in errors.
[[nodiscard]] Result<CharacterFile> characterFileFromJson(const nlohmann::json& json,
                                                          const std::string& where);

} // namespace emotionize
