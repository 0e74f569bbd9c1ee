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
// base, in seconds. "position" defaults to true, "orientation" to false. An animation's settings
// are merged field by field (settingsFor): its own entry's where it sets a field, else "*"'s.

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
  // The stride keeps the source's root path and footprints (as --keep-path): for clips that
  // must end where they did.
  std::optional<bool> keep_path;
};

struct CharacterFile {
  MappingOverrides mapping;
  std::map<std::string, AnimationSettings> animations; // key: animation name, "*" = all
};

[[nodiscard]] Result<CharacterFile> readCharacterFile(const std::filesystem::path& path);
// The same from parsed JSON; `where` names the source in errors.
[[nodiscard]] Result<CharacterFile> characterFileFromJson(const nlohmann::json& json,
                                                          const std::string& where);

// What a command's --character and --map flags give (either path may be empty): the character
// file, with its mapping replaced by the --map file's when both are given (--map wins).
[[nodiscard]] Result<CharacterFile> readCharacterAndMap(const std::filesystem::path& characterFile,
                                                        const std::filesystem::path& mapFile);

// The settings of the animation named `animation`: each field from its own entry when that
// sets it (a main effector, boundaries or targets), else from the "*" entry's.
[[nodiscard]] AnimationSettings settingsFor(const CharacterFile& character,
                                            const std::string& animation);

} // namespace emotionize
