#pragma once
// Parsing a .gltf / .glb file into a tinygltf::Model, safely: the step before validation.
//
// - Every external URI (buffers, images) must stay inside the input's folder: a URI that is
//   absolute, has a scheme, or climbs out with `..` is refused with its JSON path before
//   tinygltf runs; tinygltf's file reads are also fenced to that folder (it would otherwise fall
//   back to the working directory, expand `~`, and follow symlinks out).
// - The file and every buffer or image file it names must be a regular file of at most 1 GiB
//   (core/bounded_file.hpp; a FIFO is refused, not waited on). A .glb container is checked
//   whole (io/glb_container.hpp); the JSON goes through the strict parser (core/json_text.hpp:
//   nesting depth, duplicate keys) and the rules of io/gltf_json_rules.hpp (asset.version 2.x,
//   integer properties that are non-negative integers) before tinygltf parses it.
// - Images are never decoded: their encoded bytes are kept in Image::image with as_is = true.
// - Invalid JSON is reported with its line and column; tinygltf's errors become one Error
//   naming the file; its warnings are returned for the caller's notes.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/result.hpp"

namespace emotionize {

struct GltfDocument {
  tinygltf::Model model;
  bool binary = false; // a .glb container (told by its first bytes, whatever the extension)
  std::vector<std::filesystem::path> external_files; // buffer and image files read
  std::vector<std::string> warnings;
};

// Errors use the file's name as their location. A file named .glb must be a .glb container.
[[nodiscard]] Result<GltfDocument> loadGltfDocument(const std::filesystem::path& path);

// The same for a .gltf or .glb held in memory (`name` locates errors; a name ending in .glb must
// be a .glb container). It may not name external files: every buffer and image must be a data:
// URI or the GLB's binary chunk.
[[nodiscard]] Result<GltfDocument> parseGltfDocument(std::span<const unsigned char> bytes,
                                                     const std::string& name);

} // namespace emotionize
