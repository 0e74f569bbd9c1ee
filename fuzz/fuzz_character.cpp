// libFuzzer entry for the character file reader (--character): strict JSON
// (core/json_text.hpp), then the mapping and per-animation settings. Any bytes must give a
// character file or an Error, never a crash or an exception.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/json_text.hpp"
#include "mapping/character_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  emotionize::Result<nlohmann::json> json = emotionize::parseJson(text, "fuzz.json");
  if (json) {
    (void)emotionize::characterFileFromJson(*json, "fuzz.json");
  }
  return 0;
}
