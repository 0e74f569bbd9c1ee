#pragma once
// The one entry point for reading motion input: picks the reader by the file's extension
// (.bvh, .gltf, .glb, .fbx, .dae, in any letter case). Any other extension is an error naming the
// file and the extensions that are understood; the content is never sniffed, so a file's name says
// how it is read.

#include <filesystem>

#include "core/result.hpp"
#include "io/bvh_reader.hpp"
#include "io/motion_file.hpp"

namespace emotionize {

struct ReadOptions {
  BvhReadOptions bvh;
};

Result<MotionFile> readMotionFile(const std::filesystem::path& path, const ReadOptions& options);

} // namespace emotionize
