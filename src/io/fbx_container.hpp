#pragma once
// A structural check of an .fbx file before Assimp parses it, so that damaged or unsupported
// files get an exact message (with the byte offset) instead of whatever the parser makes of
// them.
//
// Binary FBX: the 23-byte magic "Kaydara FBX Binary  \0\x1a\0", a version (7000 to 7700: FBX
// 7.x; older versions are refused), then node records (32-bit offsets before 7500, 64-bit from
// 7500 on). Every record must end inside the file and after its header, its properties must fit
// their declared length (a property count larger than the bytes it claims is refused before
// anything is allocated), every property has a known type code and a size within the record,
// nested lists end with a null record exactly at the record's end, nesting is at most 64 deep,
// and the top-level list ends with a null record.
// ASCII FBX: text whose header names FBXVersion 7000 to 7700.

#include <cstdint>
#include <filesystem>
#include <span>

#include "core/result.hpp"

namespace emotionize {

struct FbxContainer {
  bool binary = false;
  std::uint32_t version = 0; // 7400 for FBX 7.4
};

// `file` is the name errors start with; `bytes` the whole file.
[[nodiscard]] Result<FbxContainer> checkFbxContainer(std::span<const unsigned char> bytes,
                                                     const std::string& file);

} // namespace emotionize
