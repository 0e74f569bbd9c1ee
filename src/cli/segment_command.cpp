// emotionize segment INPUT: finds the periods and foot contacts of every animation of INPUT,
// prints them as a table and writes the report (docs/report.md), by default as
// <stem>.report.json next to the input.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "cli/command_input.hpp"
#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"
#include "core/file_identity.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/atomic_file.hpp"
#include "mapping/mapping_json.hpp"
#include "pipeline/report.hpp"
#include "segment/action_class.hpp"
#include "segment/segment_settings.hpp"
#include "segment/segmentation_json.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

struct SegmentCommandOptions {
  fs::path input;
  fs::path report;
  fs::path map_file;
  fs::path character_file;
};

void printTable(const PreparedClip& s) {
  const Clip& clip = s.clip();
  const Segmentation& seg = s.segmentation();
  const int joint = seg.main_effector_joint;
  std::printf("animation '%s': %d frames at %g fps (%.3f s), main effector %s (%s)\n",
              clip.name.c_str(), clip.frameCount(), clip.fps, clip.duration(),
              std::string(roleName(seg.main_effector)).c_str(),
              joint >= 0 ? clip.skeleton.names[joint].c_str() : "unmapped");
  std::printf("  action: %s (hips travel %.2f m, %d contact alternations)\n",
              std::string(actionClassName(seg.action.action)).c_str(),
              static_cast<double>(seg.action.travel_m), seg.action.contact_alternations);
  std::printf("  %-6s %-11s %-17s %-9s %9s %8s\n", "period", "frames", "time (s)", "category",
              "peak m/s", "path m");
  int index = 1;
  for (const Period& p : seg.periods) {
    const std::string frames = std::to_string(p.start_frame) + "-" + std::to_string(p.end_frame);
    char times[64];
    std::snprintf(times, sizeof times, "%.3f-%.3f", clip.timeOf(p.start_frame),
                  clip.timeOf(p.end_frame));
    std::printf("  %-6d %-11s %-17s %-9s %9.2f %8.2f\n", index++, frames.c_str(), times,
                std::string(periodCategoryName(p.category)).c_str(),
                static_cast<double>(p.peak_speed_mps), static_cast<double>(p.path_length_m));
  }
  if (seg.contacts.empty()) {
    std::printf("  no foot contacts\n");
    return;
  }
  std::printf("  %-7s %-5s %-11s %s\n", "contact", "side", "frames", "time (s)");
  index = 1;
  for (const FootContact& c : seg.contacts) {
    const std::string frames = std::to_string(c.start_frame) + "-" + std::to_string(c.end_frame);
    std::printf("  %-7d %-5s %-11s %.3f-%.3f\n", index++, std::string(sideName(c.side)).c_str(),
                frames.c_str(), clip.timeOf(c.start_frame), clip.timeOf(c.end_frame));
  }
}

fs::path defaultReportPath(const fs::path& input) {
  return input.parent_path() / (input.stem().string() + ".report.json");
}

int runSegment(const SegmentCommandOptions& options) {
  const std::optional<CharacterFile> character =
      readCharacterLogged(options.character_file, options.map_file);
  if (!character) {
    return kExitUsage;
  }
  const fs::path report_path =
      options.report.empty() ? defaultReportPath(options.input) : options.report;
  ReadFiles read;
  read.add(options.input, "the input");
  if (!options.map_file.empty()) {
    read.add(options.map_file, "the mapping file");
  }
  if (!options.character_file.empty()) {
    read.add(options.character_file, "the character file");
  }
  if (const Status free = read.checkOutput(report_path, "choose another -o/--output path"); !free) {
    spdlog::error("{}", free.error().message());
    return kExitUsage;
  }

  std::optional<MotionFile> file = readInputLogged(options.input, spdlog::level::info);
  if (!file) {
    return kExitInputFailed;
  }
  if (file->clips.empty()) {
    spdlog::error("{}: the file has no animation", options.input.string());
    return kExitInputFailed;
  }
  std::vector<PreparedClip> results;
  for (Clip& clip : file->clips) {
    const std::string name = clip.name;
    const SegmentOptions segmentOptions = segmentOptionsFor(settingsFor(*character, name));
    Result<PreparedClip> prepared =
        prepareClip(std::move(clip), character->mapping, segmentOptions);
    if (!prepared) {
      spdlog::error("{}: {}: {}", options.input.string(), name, prepared.error().message());
      return kExitInputFailed;
    }
    for (const std::string& warning : prepared->mapping().warnings) {
      spdlog::warn("{}: {}: {}", options.input.string(), name, warning);
    }
    results.push_back(std::move(prepared.value()));
  }

  std::vector<ReportAnimation> animations;
  for (const PreparedClip& s : results) {
    printTable(s);
    animations.push_back({&s.clip(), &s.segmentation(), {}});
  }
  // One mapping section per file: a file's animations share its skeleton, and the first
  // animation's mapping and character frame stand for them (docs/report.md).
  const PreparedClip& first = results.front();
  const std::string text = formatReport(buildReport(
      options.input, mappingToJson(first.mapping(), first.clip().skeleton), animations));
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  if (const Status written = writeFileAtomically(report_path, {bytes, text.size()}); !written) {
    spdlog::error("{}", written.error().message());
    return kExitOutputFailed;
  }
  std::printf("report written to %s\n", report_path.string().c_str());
  return kExitSuccess;
}

} // namespace

Subcommand addSegmentCommand(CLI::App& app) {
  auto options = std::make_shared<SegmentCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "segment", "Find the periods and foot contacts of INPUT and write its report");
  sub->add_option("input", options->input, "BVH, glTF or GLB file")->required();
  sub->add_option("-o,--output", options->report,
                  "report path (default: <stem>.report.json next to the input)");
  sub->add_option("--map", options->map_file, "joint mapping (JSON, role -> joint name)");
  sub->add_option("--character", options->character_file,
                  "character file: mapping and per-animation settings (JSON)");
  return {sub, [options]() {
            setupLogging(LogFormat::text, Verbosity::normal);
            return runSegment(*options);
          }};
}

} // namespace emotionize
