#include "cli/command_input.hpp"

#include <string>

#include "io/motion_reader.hpp"

namespace emotionize {

std::optional<CharacterFile> readCharacterLogged(const std::filesystem::path& characterFile,
                                                 const std::filesystem::path& mapFile) {
  Result<CharacterFile> character = readCharacterAndMap(characterFile, mapFile);
  if (!character) {
    spdlog::error("{}", character.error().message());
    return std::nullopt;
  }
  return std::move(character.value());
}

std::optional<MotionFile> readInputLogged(const std::filesystem::path& input,
                                          spdlog::level::level_enum notes) {
  Result<MotionFile> file = readMotionFile(input, {});
  if (!file) {
    spdlog::error("{}", file.error().message());
    return std::nullopt;
  }
  for (const std::string& note : file->notes) {
    spdlog::log(notes, "{}: {}", input.string(), note);
  }
  return std::move(file.value());
}

} // namespace emotionize
