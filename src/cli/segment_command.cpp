// emotionize segment INPUT: finds the periods and foot contacts of every animation of INPUT,
// prints them as a table and writes the segmentation report (docs/report.md).

#include <filesystem>
#include <string>

#include <spdlog/spdlog.h>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"

namespace emotionize {
namespace {

struct SegmentCommandOptions {
  std::filesystem::path input;
  std::filesystem::path report;
  std::filesystem::path map_file;
  std::filesystem::path character_file;
};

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
                  "character file (mapping and per-animation settings)");
  return {sub, [options]() {
            spdlog::error("{}: segmentation is not available in this build yet",
                          options->input.string());
            return static_cast<int>(kExitInputFailed);
          }};
}

} // namespace emotionize
