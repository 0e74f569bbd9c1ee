#pragma once
// What the main command was asked to do, as typed on the command line (filled by CLI11 in
// cli/convert_command.cpp, or directly by tests). Nothing here is validated yet: runConvert
// (pipeline/convert.hpp) checks every value into a ConvertPlan (pipeline/convert_plan.hpp)
// before any work starts, so a bad flag, emotion or mapping file is a usage error (exit 1),
// never a per-file failure.

#include <optional>
#include <string>
#include <vector>

namespace emotionize {

struct ConvertOptions {
  // Files, directories (searched recursively for .bvh .gltf .glb .fbx .dae), "@list.txt" (one path
  // per line) or "-" (the list on standard input).
  std::vector<std::string> inputs;
  // Shipped emotion names or profile paths; empty = every shipped emotion except neutral.
  std::vector<std::string> emotions;
  double intensity = 1.0;        // 0..2
  std::vector<std::string> only; // domains to run (speed, range, posture); empty = all
  std::vector<std::string> skip; // domains to leave out
  std::string out_dir;           // empty = next to each input
  std::string name_pattern = "{stem}.{emotion}.{ext}";
  std::string format;              // "glb", "gltf", "bvh" or empty = same as input (BVH -> glb)
  std::string up = "auto";         // BVH input's up axis: "auto", "y" or "z"
  std::string clip_name;           // animation name pattern; empty = "{name}_{emotion}"
  bool combine = false;            // one {stem}.emotions.{ext} per input with every variant
  bool body_mesh = true;           // BVH input: add the procedural body mesh
  std::optional<double> bvh_scale; // BVH units to metres; unset = detect
  std::string map_file;            // role -> joint JSON
  std::string character_file;      // mapping + per-animation settings
  bool constraints = true;         // foot contacts and effector targets
  bool keep_path = false;          // the stride keeps the source's root path and footprints
  bool quality_errors = false;     // a motion-quality breach fails the input (else a warning)
  int jobs = 0;                    // 0 = number of cores
  std::string shard;               // "K/N", empty = everything
  bool dry_run = false;            // do all the work except writing
  bool preview = false;     // also write {stem}.preview.png and .html (pipeline/preview_output.hpp)
  std::string preview_clip; // the animation to preview; empty = the first
};

} // namespace emotionize
