#pragma once
// For fuzz targets whose reader takes a path: each input is written to `name` in a private
// temporary folder (made once per process), read with `read`, and removed. Any bytes must give
// clips or an Error, never a crash; a clip the reader returns must be valid (else abort).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/result.hpp"
#include "io/motion_file.hpp"

namespace emotionize::fuzz {

inline const std::filesystem::path& fuzzFolder() {
  static const std::filesystem::path folder = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "emotionize-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::abort();
    }
    return std::filesystem::path(pattern);
  }();
  return folder;
}

template <typename Reader>
void readAsFile(const std::uint8_t* data, std::size_t size, const std::string& name, Reader read) {
  const std::filesystem::path path = fuzzFolder() / name;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  Result<MotionFile> file = read(path);
  if (file.ok()) {
    for (const Clip& clip : file->clips) {
      if (clip.validate()) {
        std::abort(); // the reader promised a valid clip
      }
    }
  }
  std::filesystem::remove(path);
}

} // namespace emotionize::fuzz
