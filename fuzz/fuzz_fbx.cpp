// libFuzzer entry for the FBX reader (binary and ASCII FBX): the container check
// (io/fbx_container.hpp), then Assimp, the skeleton with its helper nodes folded, the clips and
// the mesh document. The reader takes a path (Assimp and the textures beside the input resolve
// against its folder), so each input is written to input.fbx in a private temporary folder.
// Any bytes must give clips or an Error, never a crash; parsed clips must be valid. Assimp is
// the system's library, not instrumented: coverage guides through our code, and a crash inside
// Assimp on bytes our check let through still stops the run.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "io/fbx_reader.hpp"

namespace {

const std::filesystem::path& fuzzFolder() {
  static const std::filesystem::path folder = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "emotionize-fuzz-fbx-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::abort();
    }
    return std::filesystem::path(pattern);
  }();
  return folder;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = fuzzFolder() / "input.fbx";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  emotionize::Result<emotionize::MotionFile> file = emotionize::readFbx(path);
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
