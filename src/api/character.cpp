// include/emotionize/character.hpp over mapping/character_file.hpp.

#include <emotionize/character.hpp>

#include "api/handles.hpp"
#include "core/json_text.hpp"

namespace emotionize::api {

Character::Character() : impl_(std::make_shared<const Impl>()) {}

Result<Character> loadCharacter(const std::filesystem::path& characterFile,
                                const std::filesystem::path& mapFile) {
  Result<CharacterFile> file = readCharacterAndMap(characterFile, mapFile);
  if (!file) {
    return file.error();
  }
  return detail::Access::make<Character>({std::move(file.value())});
}

Result<Character> parseCharacter(std::string_view json, const std::string& name) {
  Result<nlohmann::json> parsed = parseJson(json, name);
  if (!parsed) {
    return parsed.error();
  }
  Result<CharacterFile> file = characterFileFromJson(*parsed, name);
  if (!file) {
    return file.error();
  }
  return detail::Access::make<Character>({std::move(file.value())});
}

} // namespace emotionize::api
