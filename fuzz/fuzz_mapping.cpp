// libFuzzer entry for the mapping file reader (--map): strict JSON (core/json_text.hpp), then
// role -> joint name. Any bytes must give overrides or an Error, never a crash or an exception.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/json_text.hpp"
#include "mapping/mapping_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  emotionize::Result<nlohmann::json> json = emotionize::parseJson(text, "fuzz.json");
  if (json) {
    (void)emotionize::overridesFromJson(*json, "fuzz.json", "");
  }
  return 0;
}
