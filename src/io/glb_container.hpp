#pragma once
// The binary glTF container (.glb), split and checked against the glTF 2.0 rules before
// tinygltf sees it: the 12-byte header ("glTF", version 2, total length equal to the file's
// size: nothing after the last chunk), then chunks of 8-byte header and data, each inside the
// declared length with a length that is a multiple of 4; the first chunk JSON, at most one BIN
// chunk, directly after it; chunks of unknown type are skipped, as the specification asks.
// Errors name the file and the byte offset: "rig.glb: a second BIN chunk at byte 1064; a .glb
// holds at most one".

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/result.hpp"

namespace emotionize {

struct GlbChunks {
  std::string_view json;
  std::span<const unsigned char> bin; // empty when the file has no BIN chunk
};

// `bytes` must start with the magic "glTF" (the caller decides binary or not by it).
[[nodiscard]] Result<GlbChunks> splitGlb(std::span<const unsigned char> bytes,
                                         const std::string& file);

} // namespace emotionize
