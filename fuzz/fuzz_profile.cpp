// libFuzzer entry for the emotion profile parser (strict JSON, core/json_text.hpp, then the
// profile schema): any bytes must give a profile or an Error, never a crash, a hang or an
// uncaught exception (deep nesting, duplicate keys, 1e400 included).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "emotion/profile_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)emotionize::parseEmotionProfile(text, "fuzz.json");
  return 0;
}
