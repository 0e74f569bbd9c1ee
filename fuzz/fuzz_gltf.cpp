// libFuzzer entry for the glTF reader. The reader takes a path (external buffers resolve
// against the file's folder), so each input is written to a file in a private temporary folder:
// as .glb when it starts with the binary container's magic "glTF", else as .gltf. Any bytes
// must give clips or an Error, never a crash; parsed clips must be valid.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "file_input.hpp"
#include "io/gltf_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  emotionize::fuzz::readAsFile(
      data, size, binary ? "input.glb" : "input.gltf",
      [](const std::filesystem::path& path) { return emotionize::readGltf(path); });
  return 0;
}
