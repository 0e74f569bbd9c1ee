#pragma once
// emotionize public API: the command line's main job as a function, for tools that convert
// files in bulk: every input (files, folders searched recursively, @list files, "-" for a
// list on `standardInput`) read, mapped, segmented, turned into each emotion's variant and
// written with its report, files in parallel, atomically, one bad file never stopping the
// others. The options are the command line's (README: Usage); nothing is validated before
// convertFiles, which checks every value before any work (a bad one is usage_error).
//
// Progress and per-file results are logged through spdlog's default logger, as the command
// line shows them; the caller configures it.

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <emotionize/result.hpp>

namespace emotionize::api {

struct ConvertOptions {
  std::vector<std::string> inputs;   // files, folders, "@list.txt", "-"
  std::vector<std::string> emotions; // shipped names or profile paths; empty = all but neutral
  double intensity = 1.0;            // 0..2
  std::vector<std::string> only;     // modifiers to run (README's names); empty = all
  std::vector<std::string> skip;     // modifiers to leave out
  std::string out_dir;               // empty = next to each input
  std::string name_pattern = "{stem}.{emotion}.{ext}";
  std::string format;              // "glb", "gltf", "bvh"; empty = the input's (BVH -> glb)
  std::string up = "auto";         // BVH input's up axis: "auto", "y" or "z"
  std::string clip_name;           // animation name pattern; empty = "{name}_{emotion}"
  bool combine = false;            // one {stem}.emotions.{ext} per input with every variant
  bool body_mesh = true;           // inputs without a mesh get the procedural body
  std::optional<double> bvh_scale; // BVH units to metres; unset = detect
  std::string map_file;            // role -> joint JSON
  std::string character_file;      // mapping + per-animation settings
  bool constraints = true;         // foot contacts and effector targets
  bool keep_path = false;          // the stride keeps the source's root path and footprints
  bool quality_errors = false;     // a motion-quality breach fails the input
  int jobs = 0;                    // 0 = number of cores
  std::string shard;               // "K/N", empty = everything
  bool dry_run = false;            // all the work except writing
  bool preview = false;            // also {stem}.preview.png and .html
  std::string preview_clip;        // the animation to preview; empty = the first
};

enum class ProgressStyle { live, lines, silent }; // a status line, a line per file, errors only

struct ConvertOutcome {
  std::optional<Error> usage_error; // set when nothing was started
  std::size_t converted = 0;
  std::size_t input_failed = 0;
  std::size_t output_failed = 0;
  std::size_t skipped = 0;     // named twice
  std::size_t not_started = 0; // interrupted run
};

[[nodiscard]] ConvertOutcome convertFiles(const ConvertOptions& options,
                                          std::istream& standardInput, ProgressStyle progress);

// SIGINT and SIGTERM without partial files: blocks both in the calling thread (call from main
// before any thread starts) and handles them on a thread of their own, which lets the writes
// in flight finish and then ends the process by that signal. False when that thread could not
// be started (the signals then keep their default action). This is process-wide by nature: a
// host that handles signals itself does not call it.
bool installInterruptHandling();
// When SIGINT or SIGTERM arrived, waits for the handler to end the process by it.
void endIfInterrupted();

} // namespace emotionize::api
