// emotionize map INPUT: shows which joint of INPUT plays each humanoid role and how it was
// found; --write-json writes the mapping in the format --map reads back
// (mapping/mapping_json.hpp), a starting point for correcting it by hand.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "cli/command_input.hpp"
#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"
#include "core/file_identity.hpp"
#include "core/json_text.hpp"
#include "io/atomic_file.hpp"
#include "mapping/joint_mapper.hpp"
#include "mapping/mapping_json.hpp"

namespace emotionize {
namespace {

struct MapCommandOptions {
  std::filesystem::path input;
  std::filesystem::path map_file;
  std::filesystem::path character_file;
  std::filesystem::path write_json;
  std::string clip;
};

// The clip named `name`, or the first when no name is given; nullptr when there is none.
const Clip* chooseClip(const MotionFile& file, const std::string& name) {
  for (const Clip& clip : file.clips) {
    if (name.empty() || clip.name == name) {
      return &clip;
    }
  }
  return nullptr;
}

std::string clipNames(const MotionFile& file) {
  std::string names;
  for (const Clip& clip : file.clips) {
    names += (names.empty() ? "'" : ", '") + clip.name + "'";
  }
  return names.empty() ? "none" : names;
}

void printTable(const HumanoidMapping& mapping, const Skeleton& skeleton) {
  std::printf("%-14s %-32s %-10s %s\n", "role", "joint", "found by", "category");
  for (const RoleInfo& info : roleTable()) {
    const RoleAssignment& a = mapping.roles[static_cast<int>(info.role)];
    const std::string joint = a.joint >= 0 ? skeleton.names[a.joint] : "-";
    std::printf("%-14s %-32s %-10s %s\n", std::string(info.name).c_str(), joint.c_str(),
                std::string(matchSourceName(a.source)).c_str(),
                std::string(categoryName(info.category)).c_str());
  }
  const CharacterFrame& f = mapping.frame;
  std::printf("up (%.3f, %.3f, %.3f)  forward (%.3f, %.3f, %.3f)  right (%.3f, %.3f, %.3f)  "
              "height %.3f m\n",
              f.up.x, f.up.y, f.up.z, f.forward.x, f.forward.y, f.forward.z, f.right.x, f.right.y,
              f.right.z, f.height_m);
}

int runMap(const MapCommandOptions& options) {
  setupLogging(LogFormat::text, Verbosity::normal);
  if (!options.write_json.empty()) {
    ReadFiles read;
    read.add(options.input, "the input");
    if (!options.map_file.empty()) {
      read.add(options.map_file, "the mapping file");
    }
    if (!options.character_file.empty()) {
      read.add(options.character_file, "the character file");
    }
    if (const Status free =
            read.checkOutput(options.write_json, "choose another --write-json path");
        !free) {
      spdlog::error("{}", free.error().message());
      return kExitUsage;
    }
  }
  const std::optional<CharacterFile> character =
      readCharacterLogged(options.character_file, options.map_file);
  if (!character) {
    return kExitUsage;
  }
  const std::optional<MotionFile> file = readInputLogged(options.input, spdlog::level::debug);
  if (!file) {
    return kExitInputFailed;
  }
  const Clip* clip = chooseClip(*file, options.clip);
  if (clip == nullptr) {
    spdlog::error("{}: no animation named '{}' (animations: {})", options.input.string(),
                  options.clip, clipNames(*file));
    return kExitInputFailed;
  }
  const Result<HumanoidMapping> mapping = mapHumanoid(*clip, character->mapping);
  if (!mapping) {
    spdlog::error("{}: {}", options.input.string(), mapping.error().message());
    return kExitInputFailed;
  }
  for (const std::string& warning : mapping->warnings) {
    spdlog::warn("{}: {}", options.input.string(), warning);
  }
  printTable(*mapping, clip->skeleton);
  if (!options.write_json.empty()) {
    Result<std::string> json =
        dumpJson(mappingFileJson(*mapping, clip->skeleton), 2, options.write_json.string());
    if (!json) {
      spdlog::error("{}", json.error().message());
      return kExitInputFailed;
    }
    const std::string text = *json + "\n";
    const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
    if (const Status written = writeFileAtomically(options.write_json, {bytes, text.size()});
        !written) {
      spdlog::error("{}", written.error().message());
      return kExitOutputFailed;
    }
  }
  return kExitSuccess;
}

} // namespace

Subcommand addMapCommand(CLI::App& app) {
  auto options = std::make_shared<MapCommandOptions>();
  CLI::App* sub = app.add_subcommand("map", "Show the humanoid joint mapping of INPUT");
  sub->add_option("input", options->input, "BVH, glTF or GLB file")->required();
  sub->add_option("--map", options->map_file, "joint mapping to apply (JSON, role -> joint name)");
  sub->add_option("--character", options->character_file,
                  "character file whose mapping to apply (--map wins over it)");
  sub->add_option("--write-json", options->write_json,
                  "write the mapping as JSON (role -> joint name, the format --map reads)");
  sub->add_option("--clip", options->clip, "the animation to map (default: the first)");
  return {sub, [options]() { return runMap(*options); }};
}

} // namespace emotionize
