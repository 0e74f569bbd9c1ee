#pragma once
// Reading a whole file the tool was given (an input, a glTF buffer, a profile, a mapping or
// character file, a list), safely: it must be a regular file no larger than a stated limit,
// and both are checked on the open descriptor before a byte is read. A FIFO, device, socket or
// folder is refused without blocking (it is opened non-blocking), so `/dev/zero` or a named pipe
// cannot grow memory or hang the run; a file that grows or shrinks while it is read is an
// error. Errors name the path: "walk.bvh: expected a BVH file of at most 1073741824 bytes,
// found 1610612736", "sad.json: expected a regular file, found a FIFO".

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string_view>

#include "core/result.hpp"

namespace emotionize {

// Motion files (BVH, .gltf, .glb) and the glTF buffers they name: 1 GiB.
inline constexpr std::uintmax_t kMaxMotionFileBytes = std::uintmax_t{1} << 30;
// Configuration files (emotion profiles, mapping and character files) and input lists: 16 MiB.
inline constexpr std::uintmax_t kMaxConfigFileBytes = std::uintmax_t{16} << 20;

// The bytes of a file, not zero-filled before the read (a clip can be a gigabyte of text).
struct FileBytes {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;

  [[nodiscard]] std::string_view text() const { return {data.get(), size}; }
  [[nodiscard]] std::span<const unsigned char> bytes() const {
    return {reinterpret_cast<const unsigned char*>(data.get()), size};
  }
};

// `kind` names the file in the size message, with its article ("a BVH file", "an emotion
// profile").
[[nodiscard]] Result<FileBytes> readBoundedFile(const std::filesystem::path& path,
                                                std::uintmax_t limit, std::string_view kind);

} // namespace emotionize
