// libFuzzer entry for the glTF reader. The reader takes a path (external buffers resolve
// against the file's folder), so each input is written to a file in a private temporary folder:
// as .glb when it starts with the binary container's magic "glTF", else as .gltf. Any bytes
// must give clips or an Error, never a crash; parsed clips must be valid.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "io/gltf_reader.hpp"

namespace {

const std::filesystem::path& fuzzFolder() {
  static const std::filesystem::path folder = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "emotionize-fuzz-gltf-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::abort();
    }
    return std::filesystem::path(pattern);
  }();
  return folder;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::filesystem::path path = fuzzFolder() / (binary ? "input.glb" : "input.gltf");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  emotionize::Result<emotionize::MotionFile> file = emotionize::readGltf(path);
  if (file.ok()) {
    for (const emotionize::Clip& clip : file->clips) {
      if (clip.validate()) {
        std::abort(); // the reader promised a valid clip
      }
    }
  }
  std::filesystem::remove(path);
  return 0;
}
