#pragma once
// What the map and segment subcommands read before their own work, each failure logged (the
// caller returns its exit code): the character file with --map's mapping
// (mapping/character_file.hpp readCharacterAndMap; a bad one is a usage error, kExitUsage) and
// the input's motion file (its reader's notes logged at level `notes`; a bad one fails the
// input, kExitInputFailed).

#include <filesystem>
#include <optional>

#include <spdlog/spdlog.h>

#include "io/motion_file.hpp"
#include "mapping/character_file.hpp"

namespace emotionize {

[[nodiscard]] std::optional<CharacterFile>
readCharacterLogged(const std::filesystem::path& characterFile,
                    const std::filesystem::path& mapFile);

[[nodiscard]] std::optional<MotionFile> readInputLogged(const std::filesystem::path& input,
                                                        spdlog::level::level_enum notes);

} // namespace emotionize
