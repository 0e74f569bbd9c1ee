// emotionize map INPUT: shows which joint of INPUT plays each humanoid role and how it was
// found; --write-json writes the mapping in the format --map reads back.

#include <filesystem>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"

namespace emotionize {
namespace {

struct MapCommandOptions {
  std::filesystem::path input;
  std::filesystem::path map_file;
  std::filesystem::path write_json;
  std::string clip;
};

} // namespace

Subcommand addMapCommand(CLI::App& app) {
  auto options = std::make_shared<MapCommandOptions>();
  CLI::App* sub = app.add_subcommand("map", "Show the humanoid joint mapping of INPUT");
  sub->add_option("input", options->input, "BVH, glTF or GLB file")->required();
  sub->add_option("--map", options->map_file, "joint mapping to apply (JSON, role -> joint name)");
  sub->add_option("--write-json", options->write_json, "write the mapping as JSON to this path");
  sub->add_option("--clip", options->clip, "the animation to map (default: the first)");
  return {sub, [options]() {
            spdlog::error("{}: the map command needs the motion readers, not linked yet",
                          options->input.string());
            return static_cast<int>(kExitInputFailed);
          }};
}

} // namespace emotionize
