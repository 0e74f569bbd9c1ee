#pragma once
// What a reader hands to the rest of the program: the clips of one input file, plus what the
// writers need to keep of the input: for glTF input the parsed source document (everything
// that is not animation), for BVH input its layout (channels, End Sites, units). Nothing past
// the readers looks inside GltfSource or BvhLayout; they only travel to the writers.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/clip.hpp"

namespace emotionize {

enum class MotionFormat { bvh, gltf, glb, fbx, collada };

struct GltfSource; // defined in io/gltf_source.hpp
struct BvhLayout;  // defined in io/bvh_layout.hpp

struct MotionFile {
  std::filesystem::path path;
  MotionFormat format = MotionFormat::bvh;
  // One clip per BVH file, one per glTF animation (in document order, names kept). For glTF,
  // every clip has the same skeleton: one joint per node of the document.
  std::vector<Clip> clips;
  // The input's own name of each clip, "" where the file gives none (BVH files, unnamed glTF
  // animations): output names then come from the file's stem.
  std::vector<std::string> clip_names;
  std::shared_ptr<const GltfSource> gltf; // null for BVH input
  // The other files the reader read (a glTF's buffer and image files), so that no output
  // replaces them either.
  std::vector<std::filesystem::path> external_files;
  std::shared_ptr<const BvhLayout> bvh; // null for glTF input
  // False when the format does not say which axis is up (BVH): the pipeline then detects it
  // from the character and turns the clips to +Y up. glTF is +Y up by definition.
  bool up_axis_declared = true;
  // What the reader decided on the user's behalf (units detected, sampling rate chosen, ...),
  // one sentence each, for the caller to log.
  std::vector<std::string> notes;
};

} // namespace emotionize
