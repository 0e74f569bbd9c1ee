// emotionize tracks INPUT: the model-space positions of every mapped joint of one animation of
// INPUT, frame by frame, as CSV, for plotting and inspecting outputs (scripts/plot-motion):
//   frame,time_s,role,x,y,z
// one row per frame and mapped role (role order as in docs/report.md's mapping), metres in the
// file's space, times in the clip's own time base. Reads anything emotionize reads, its own
// outputs included.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"
#include "io/atomic_file.hpp"
#include "io/motion_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "mapping/mapping_json.hpp"
#include "quality/model_frames.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

struct TracksCommandOptions {
  fs::path input;
  fs::path output; // empty = standard output
  fs::path map_file;
  std::string clip; // empty = the first animation
};

std::string tracksCsv(const Clip& clip, const HumanoidMapping& mapping) {
  std::vector<int> joints;
  for (const RoleAssignment& role : mapping.roles) {
    joints.push_back(role.joint);
  }
  const ModelFrames frames(clip, joints);
  std::string csv = "frame,time_s,role,x,y,z\n";
  char row[160];
  for (int k = 0; k < frames.frameCount(); ++k) {
    for (int r = 0; r < kRoleCount; ++r) {
      if (mapping.roles[r].joint < 0) {
        continue;
      }
      const glm::vec3 p = frames.position(k, mapping.roles[r].joint);
      std::snprintf(row, sizeof row, "%d,%.6f,%s,%.6f,%.6f,%.6f\n", k, clip.timeOf(k),
                    std::string(roleName(static_cast<Role>(r))).c_str(), p.x, p.y, p.z);
      csv += row;
    }
  }
  return csv;
}

int runTracks(const TracksCommandOptions& options) {
  MappingOverrides overrides;
  if (!options.map_file.empty()) {
    Result<MappingOverrides> read = readMappingFile(options.map_file);
    if (!read) {
      spdlog::error("{}", read.error().message());
      return kExitUsage;
    }
    overrides = std::move(*read);
  }
  Result<MotionFile> file = readMotionFile(options.input, {});
  if (!file) {
    spdlog::error("{}", file.error().message());
    return kExitInputFailed;
  }
  const Clip* clip = nullptr;
  for (const Clip& candidate : file->clips) {
    if (options.clip.empty() || candidate.name == options.clip) {
      clip = &candidate;
      break;
    }
  }
  if (clip == nullptr) {
    spdlog::error("{}: no animation named '{}'", options.input.string(),
                  options.clip.empty() ? "(any)" : options.clip);
    return kExitInputFailed;
  }
  Result<HumanoidMapping> mapping = mapHumanoid(*clip, overrides);
  if (!mapping) {
    spdlog::error("{}: {}: {}", options.input.string(), clip->name, mapping.error().message());
    return kExitInputFailed;
  }
  const std::string csv = tracksCsv(*clip, *mapping);
  if (options.output.empty()) {
    std::fwrite(csv.data(), 1, csv.size(), stdout);
    return kExitSuccess;
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(csv.data());
  if (const Status written = writeFileAtomically(options.output, {bytes, csv.size()}); !written) {
    spdlog::error("{}", written.error().message());
    return kExitOutputFailed;
  }
  return kExitSuccess;
}

} // namespace

Subcommand addTracksCommand(CLI::App& app) {
  auto options = std::make_shared<TracksCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "tracks", "Write the model-space positions of INPUT's mapped joints per frame as CSV");
  sub->add_option("input", options->input, "BVH, glTF or GLB file")->required();
  sub->add_option("-o,--output", options->output, "CSV path (default: standard output)");
  sub->add_option("--clip", options->clip, "animation name (default: the first)");
  sub->add_option("--map", options->map_file, "joint mapping (JSON, role -> joint name)");
  return {sub, [options]() {
            setupLogging(LogFormat::text, Verbosity::normal);
            return runTracks(*options);
          }};
}

} // namespace emotionize
