#include "io/glb_container.hpp"

#include <cstring>

namespace emotionize {
namespace {

constexpr std::size_t kHeaderBytes = 12;
constexpr std::size_t kChunkHeaderBytes = 8;
constexpr std::uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

std::uint32_t word(std::span<const unsigned char> bytes, std::size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4); // little-endian on every host we build for
  return value;
}

std::string byteAt(std::size_t offset) {
  return "at byte " + std::to_string(offset);
}

} // namespace

Result<GlbChunks> splitGlb(std::span<const unsigned char> bytes, const std::string& file) {
  if (bytes.size() < kHeaderBytes) {
    return Error{file, "truncated: " + std::to_string(bytes.size()) +
                           " bytes, less than the 12-byte .glb header"};
  }
  if (const std::uint32_t version = word(bytes, 4); version != 2) {
    return Error{file, "expected .glb container version 2, found " + std::to_string(version)};
  }
  const std::uint32_t total = word(bytes, 8);
  if (total > bytes.size()) {
    return Error{file, "truncated: the header says " + std::to_string(total) +
                           " bytes, the file has " + std::to_string(bytes.size())};
  }
  if (total < bytes.size()) {
    return Error{file, "the header says " + std::to_string(total) + " bytes, the file has " +
                           std::to_string(bytes.size()) + ": " +
                           std::to_string(bytes.size() - total) +
                           " bytes after the end of the container"};
  }
  GlbChunks chunks;
  bool haveBin = false;
  int index = 0;
  for (std::size_t at = kHeaderBytes; at < total; ++index) {
    if (total - at < kChunkHeaderBytes) {
      return Error{file, "truncated chunk header " + byteAt(at) + ": " +
                             std::to_string(total - at) + " bytes left, a chunk header has 8"};
    }
    const std::uint32_t length = word(bytes, at);
    const std::uint32_t type = word(bytes, at + 4);
    const std::size_t data = at + kChunkHeaderBytes;
    if (length > total - data) {
      return Error{file, "the chunk " + byteAt(at) + " claims " + std::to_string(length) +
                             " bytes, past the end of the container (" + std::to_string(total) +
                             " bytes)"};
    }
    if (length % 4 != 0) {
      return Error{file, "the chunk " + byteAt(at) + " has length " + std::to_string(length) +
                             ", not a multiple of 4"};
    }
    const std::span<const unsigned char> content = bytes.subspan(data, length);
    if (index == 0) {
      if (type != kJsonChunk) {
        return Error{file, "expected the JSON chunk first " + byteAt(at)};
      }
      chunks.json = {reinterpret_cast<const char*>(content.data()), content.size()};
    } else if (type == kJsonChunk) {
      return Error{file, "a second JSON chunk " + byteAt(at) + "; a .glb holds exactly one"};
    } else if (type == kBinChunk) {
      if (haveBin) {
        return Error{file, "a second BIN chunk " + byteAt(at) + "; a .glb holds at most one"};
      }
      if (index != 1) {
        return Error{file, "the BIN chunk " + byteAt(at) + " must follow the JSON chunk"};
      }
      chunks.bin = content;
      haveBin = true;
    } // other chunk types are ignored, as glTF 2.0 asks
    at = data + length;
  }
  if (index == 0) {
    return Error{file, "expected a JSON chunk after the .glb header"};
  }
  return chunks;
}

} // namespace emotionize
