#pragma once
// What a reader hands to the rest of the program: the clips of one input file, plus (for glTF
// input) the parsed source document so the writer can keep everything that is not animation.
// Nothing past the readers looks inside GltfSource; it only travels to the writer.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/clip.hpp"

namespace emotionize {

enum class MotionFormat { bvh, gltf, glb, fbx, collada };

struct GltfSource; // defined in io/gltf_source.hpp

struct MotionFile {
  std::filesystem::path path;
  MotionFormat format = MotionFormat::bvh;
  // One clip per BVH file, one per glTF animation (in document order, names kept). For glTF,
  // every clip has the same skeleton: one joint per node of the document.
  std::vector<Clip> clips;
  std::shared_ptr<const GltfSource> gltf; // null for BVH input
  // What the reader decided on the user's behalf (units detected, sampling rate chosen, ...),
  // one sentence each, for the caller to log.
  std::vector<std::string> notes;
};

} // namespace emotionize
