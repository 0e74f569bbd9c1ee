#pragma once
// Writes clips as the animations of a glTF 2.0 document (.gltf with embedded data: URIs, or .glb
// with one binary chunk).
//
// With a source document (glTF input, io/gltf_source.hpp) the document is kept whole: scenes,
// nodes, meshes, skins, materials, textures, images (bytes unchanged), morph targets,
// extensions, extras and names. Only the animations are replaced, one per clip in order, named
// after the clip (or options.animation_names); channel targets are the nodes the clip's joints came
// from (source.joint_node). Morph-target "weights" channels of the source animation with the same
// name are kept, since a Clip does not carry them (stretched onto the clip's time span when a
// time warp changed it). Accessors and buffer views only the replaced animations used are dropped
// and all buffers are packed into one; details in io/gltf_source_rewrite.hpp.
//
// Without a source (BVH input): one node per joint (names and rest transforms kept), one skin
// over all joints with inverse bind matrices of the rest pose (so importers such as Blender's
// build an armature), and unless !body_mesh a procedural body (io/body_mesh.hpp) on an
// untransformed root node, so viewers show a figure. A skeleton with several roots gets a skin
// (and body mesh) per root, since a skin's joints must share a root. All clips must share the
// first clip's skeleton.
//
// Animation rules: per clip one time accessor (times = clip.timeOf(k), with min/max) shared by
// its samplers; LINEAR samplers for translation, rotation (unit quaternions, [x, y, z, w]) and
// scale; no byteStride on animation buffer views. A track equal to its node's own transform
// within 1e-6 at every frame is left out (a clip where every track is constant keeps its first
// joint's rotation track, since an animation needs a channel). A node that gets animated and
// had a `matrix` is rewritten as translation/rotation/scale. A node carrying a skinned mesh (and
// no children) is never animated: skinning ignores its transform.

#include <filesystem>
#include <vector>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "io/body_mesh.hpp"

namespace emotionize {

struct GltfSource; // io/gltf_source.hpp

enum class GltfContainer { gltf, glb };

struct GltfWriteOptions {
  GltfContainer container = GltfContainer::glb;
  bool body_mesh = true; // BVH input only: write the procedural body
  // The procedural body's proportions (io/body_mesh.hpp); unset = sized from the skeleton alone.
  BodyProportions body;
  // The name of each written animation, one per clip; empty = the clips' names. Clips keep
  // their input names, which say which source animation (morph weights, extras) each came from.
  std::vector<std::string> animation_names;
};

// The encoded file. Errors name the clip (and joint) or the source document's JSON path.
Result<std::vector<unsigned char>> encodeGltf(const std::vector<Clip>& clips,
                                              const GltfSource* source,
                                              const GltfWriteOptions& options);

// Encodes and writes `out` atomically (io/atomic_file.hpp).
Status writeGltf(const std::filesystem::path& out, const std::vector<Clip>& clips,
                 const GltfSource* source, const GltfWriteOptions& options);

} // namespace emotionize
