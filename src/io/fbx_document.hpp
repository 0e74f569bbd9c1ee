#pragma once
// The glTF document an FBX or Collada input becomes, so the writer keeps its meshes as it keeps a
// glTF input's (io/gltf_source.hpp): only the animations are replaced.
//
// Nodes: one per joint (node j = joint j, named after it, TRS = the joint's rest, i.e. the bind
// pose), then one root node per scene node carrying skinned meshes (named after that node, no
// transform: a skin places its vertices), which has no clip joint (node_joint -1).
// Per skinned-mesh node: one mesh with a primitive per Assimp mesh (triangles; POSITION in
// metres, unit NORMAL, TEXCOORD_0 with glTF's top-left origin, JOINTS_0 as unsigned shorts and
// WEIGHTS_0 as normalized unsigned shorts summing to exactly 65535, the four largest influences)
// and one skin over the joints its bones name, with inverse bind matrices from the bones'
// offsets, converted to metres. Meshes without bones go on their joint's node.
// Materials: the ones the carried meshes use, each with its base colour (factor, and the
// base-colour or diffuse texture when the file embeds it or it lies inside the input's folder:
// PNG or JPEG bytes embedded in the output) and double-sidedness; a texture that cannot be
// found is left out with a note, and so is the texture of a mesh without texture coordinates.
//
// When the file has no skinned or rigid mesh, or a mesh cannot be carried (a bone that names no
// joint, a vertex count over 2^32), `source` is null and a note says why: the writer then draws
// its procedural body.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <assimp/scene.h>

#include "core/result.hpp"
#include "io/assimp_scene.hpp"
#include "io/gltf_source.hpp"

namespace emotionize {

struct FbxDocument {
  std::shared_ptr<const GltfSource> source; // null: no mesh carried
  std::vector<std::string> notes;
};

[[nodiscard]] Result<FbxDocument> buildFbxDocument(const aiScene& scene, const AssimpJoints& joints,
                                                   const std::filesystem::path& input);

} // namespace emotionize
