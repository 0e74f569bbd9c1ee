// libFuzzer entry for the BVH reader: any bytes must give a clip or an Error, never a crash,
// a hang or an allocation sized by the file's claims. A parsed clip must also be valid.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/bvh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  emotionize::Result<emotionize::MotionFile> file = emotionize::parseBvh(text, "fuzz.bvh", {});
  if (file.ok()) {
    for (const emotionize::Clip& clip : file->clips) {
      if (clip.validate()) {
        std::abort(); // the reader promised a valid clip
      }
    }
  }
  return 0;
}
