#pragma once
// The validated form of ConvertOptions that every file of a batch is processed with: profiles
// loaded, mapping and character files parsed, flags checked. Built once, before any work, by
// runConvert (pipeline/convert.hpp); read-only while the workers run.

#include <optional>
#include <string>
#include <vector>

#include "emotion/profile.hpp"
#include "io/gltf_writer.hpp"
#include "io/motion_reader.hpp"
#include "mapping/character_file.hpp"
#include "modify/chain.hpp"
#include "pipeline/upright.hpp"

namespace emotionize {

struct EmotionChoice {
  std::string name; // as used in output names: the shipped name, or the profile file's stem
  EmotionProfile profile;
};

enum class OutputFormat { glb, gltf, bvh };

struct ConvertPlan {
  ReadOptions read;
  CharacterFile character; // --character with --map's mapping (readCharacterAndMap)
  std::vector<EmotionChoice> emotions;
  ChainOptions chain;
  std::optional<OutputFormat> format; // unset = same as the input (BVH -> glb)
  UpAxis up = UpAxis::detect;         // inputs without a declared up axis (pipeline/upright.hpp)
  std::string clip_name;              // --clip-name; empty = the default (animation_names.hpp)
  bool combine = false;               // every emotion in one file per input
  bool body_mesh = true;
  bool constraints = true;
  bool quality_errors = false; // a motion-quality breach (quality/limits.hpp) fails the input
  bool dry_run = false;
  bool preview = false;     // --preview
  std::string preview_clip; // --preview-clip; empty = the first animation
};

// The format an input's outputs are written in.
[[nodiscard]] OutputFormat outputFormatFor(const std::filesystem::path& input,
                                           const ConvertPlan& plan);
[[nodiscard]] const char* extensionOf(OutputFormat format); // "glb", "gltf" or "bvh"

} // namespace emotionize
