// libFuzzer entry for the FBX reader (binary and ASCII FBX): the container check
// (io/fbx_container.hpp), then Assimp, the skeleton with its helper nodes folded, the clips and
// the mesh document. The reader takes a path (Assimp and the textures beside the input resolve
// against its folder), so each input is written to input.fbx in a private temporary folder.
// Any bytes must give clips or an Error, never a crash; parsed clips must be valid. Assimp is
// the system's library, not instrumented: coverage guides through our code, and a crash inside
// Assimp on bytes our check let through still stops the run.

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "file_input.hpp"
#include "io/fbx_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  emotionize::fuzz::readAsFile(data, size, "input.fbx", [](const std::filesystem::path& path) {
    return emotionize::readFbx(path);
  });
  return 0;
}
