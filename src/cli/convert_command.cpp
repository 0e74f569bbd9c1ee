// emotionize INPUT... : the main command. Registers its options on the top-level app and, once
// parsing succeeded, sets up logging and interrupt handling, runs the batch and returns the
// exit code (cli/exit_code.hpp): 1 usage or configuration error before any work, 3 when any
// output could not be written, else 2 when any input failed, 0 when everything succeeded.

#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include <emotionize/batch.hpp>
#include <emotionize/profile.hpp>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"

namespace emotionize {
namespace {

struct ConvertCommandState {
  api::ConvertOptions options;
  bool list_emotions = false;
  bool quiet = false;
  bool verbose = false;
  std::string log_format = "text";
};

int listEmotions() {
  for (const api::ShippedProfile& emotion : api::listShippedProfiles()) {
    std::cout << emotion.name << "\t" << emotion.description << "\n";
  }
  return kExitSuccess;
}

int exitCodeFor(const api::ConvertOutcome& outcome) {
  if (outcome.usage_error) {
    return kExitUsage;
  }
  if (outcome.output_failed > 0) {
    return kExitOutputFailed;
  }
  if (outcome.input_failed > 0) {
    return kExitInputFailed;
  }
  return kExitSuccess;
}

} // namespace

CommandAction addConvertCommand(CLI::App& app) {
  auto state = std::make_shared<ConvertCommandState>();
  api::ConvertOptions& o = state->options;
  app.add_option("inputs", o.inputs,
                 "BVH/glTF/GLB files, directories (searched recursively), @list.txt, or - to "
                 "read the list from standard input");
  app.add_option("-e,--emotion", o.emotions,
                 "emotions to apply: shipped names or profile paths, comma-separated "
                 "(default: every shipped emotion except neutral)")
      ->delimiter(',');
  app.add_flag("--list-emotions", state->list_emotions, "list the shipped emotions and exit");
  app.add_option("--intensity", o.intensity,
                 "scale every parameter from the identity: 0 = unchanged, 1 = as in the "
                 "profile, 2 = exaggerated")
      ->default_val(1.0);
  auto* only =
      app.add_option("--only", o.only,
                     "run only these modifiers (range,posture,trunk,shoulders,arms,stride,speed)")
          ->delimiter(',');
  app.add_option("--skip", o.skip,
                 "leave out these modifiers (range,posture,trunk,shoulders,arms,stride,speed)")
      ->delimiter(',')
      ->excludes(only);
  app.add_option("-o,--out-dir", o.out_dir,
                 "folder for the outputs, created if missing (default: next to each input)");
  app.add_option("--name-pattern", o.name_pattern,
                 "output file name; placeholders {stem} {emotion} {ext} (the report is "
                 "{stem}.report.json)")
      ->default_val(o.name_pattern);
  app.add_option("--format", o.format, "glb, gltf or bvh (default: same as the input; BVH -> glb)");
  app.add_option("--clip-name", o.clip_name,
                 "animation names in the outputs; placeholders {name} {emotion} {index} "
                 "(default: {name}_{emotion}, neutral keeps {name})");
  app.add_flag("--combine", o.combine,
               "one {stem}.emotions.{ext} per input: the original animations and every variant");
  app.add_option("--up", o.up,
                 "BVH input's up axis: auto (detected from the character), y or z; the clip is "
                 "turned to +Y up, facing +Z")
      ->default_val(o.up);
  app.add_flag("!--no-mesh", o.body_mesh, "BVH input: do not add the procedural body mesh");
  app.add_option("--bvh-scale", o.bvh_scale,
                 "BVH units to metres (0.01 for centimetres; default: detected)");
  app.add_option("--map", o.map_file, "joint mapping file (JSON, role -> joint name)");
  app.add_option("--character", o.character_file,
                 "character file: mapping and per-animation settings (JSON)");
  app.add_flag("!--no-constraints", o.constraints,
               "do not keep planted feet and effector targets in place");
  app.add_flag("--keep-path", o.keep_path,
               "the stride keeps the source's root path and footprints (for clips that must "
               "end where they did)");
  app.add_flag("--quality-errors", o.quality_errors,
               "make motion-quality breaches (lurches, leg spins, knees past straight, feet "
               "through the floor or sliding, broken loops) errors: the input fails (exit 2) and "
               "nothing of it is written; by default they are warnings");
  app.add_option("-j,--jobs", o.jobs, "files processed in parallel (default: number of cores)");
  app.add_option("--shard", o.shard,
                 "process only slice K of N of the sorted input list (for job arrays)");
  app.add_flag("-n,--dry-run", o.dry_run, "do all the work except writing files");
  app.add_flag("--preview", o.preview,
               "also write {stem}.preview.png (poses and effector speed of every variant) and "
               "{stem}.preview.html (a player) beside the report");
  app.add_option("--preview-clip", o.preview_clip,
                 "the animation to preview (glTF input; default: the first)");
  auto* quiet = app.add_flag("-q,--quiet", state->quiet, "errors only");
  app.add_flag("-v,--verbose", state->verbose, "more detail")->excludes(quiet);
  app.add_option("--log-format", state->log_format, "text or json")
      ->check(CLI::IsMember({"text", "json"}))
      ->default_val("text");

  return [state]() {
    const Verbosity verbosity = state->quiet     ? Verbosity::quiet
                                : state->verbose ? Verbosity::verbose
                                                 : Verbosity::normal;
    const LogFormat format = parseLogFormat(state->log_format).value_or(LogFormat::text);
    setupLogging(format, verbosity);
    if (state->list_emotions) {
      return listEmotions();
    }
    if (!api::installInterruptHandling()) {
      spdlog::warn("cannot start the interrupt handler thread; SIGINT and SIGTERM stop the run "
                   "at once");
    }
    api::ProgressStyle progress = api::ProgressStyle::lines;
    if (verbosity == Verbosity::quiet) {
      progress = api::ProgressStyle::silent;
    } else if (format == LogFormat::text && verbosity == Verbosity::normal &&
               ::isatty(STDERR_FILENO) != 0) {
      progress = api::ProgressStyle::live;
    }
    const api::ConvertOutcome outcome = api::convertFiles(state->options, std::cin, progress);
    if (outcome.usage_error) {
      spdlog::error("{}", outcome.usage_error->message());
    }
    api::endIfInterrupted(); // an interrupted run ends by its signal, not with a code of its own
    return exitCodeFor(outcome);
  };
}

} // namespace emotionize
