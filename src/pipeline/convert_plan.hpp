#pragma once
// The validated form of ConvertOptions that every file of a batch is processed with: profiles
// loaded, mapping and character files parsed, flags checked. Built once, before any work, by
// runConvert (pipeline/convert.hpp); read-only while the workers run.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "emotion/profile.hpp"
#include "io/gltf_writer.hpp"
#include "io/motion_reader.hpp"
#include "mapping/character_file.hpp"
#include "modify/chain.hpp"

namespace emotionize {

struct EmotionChoice {
  std::string name; // as used in output names: the shipped name, or the profile file's stem
  EmotionProfile profile;
};

struct ConvertPlan {
  ReadOptions read;
  MappingOverrides mapping;                            // from --map, else the character file
  std::map<std::string, AnimationSettings> animations; // character file: by name, "*" = all
  std::vector<EmotionChoice> emotions;
  ChainOptions chain;
  std::optional<GltfContainer> container; // unset = same as the input (BVH -> glb)
  bool body_mesh = true;
  bool constraints = true;
  bool dry_run = false;
  bool preview = false;     // --preview
  std::string preview_clip; // --preview-clip; empty = the first animation
};

// The container an input's outputs are written in.
[[nodiscard]] GltfContainer containerFor(const std::filesystem::path& input,
                                         const ConvertPlan& plan);
[[nodiscard]] const char* extensionOf(GltfContainer container); // "glb" or "gltf"

} // namespace emotionize
