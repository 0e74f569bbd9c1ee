#pragma once
// The joints of an Assimp scene and how the file's units and axes become metres and +Y up:
// shared by the FBX/Collada reader (clips) and the document it builds for the writer (meshes).
// Internal to io/; nothing past the readers sees Assimp.
//
// Joints: every node below the scene's root node, depth-first in child order (so parents come
// first), except
// - Assimp's FBX helper nodes ("<name>_$AssimpFbx$_<part>", the pieces of an FBX transform
//   such as pre-rotations and pivots), which are folded into the joint they belong to: a joint's
//   local transform is the product of its chain (the helpers above it, then its own node);
// - leaf nodes that carry only skinned meshes (the skin, not the node, places their vertices);
//   these are mesh holders.
// The root node's own transform (Collada's <unit> and <up_axis>, as Assimp applies them) and
// FBX's GlobalSettings (UnitScaleFactor, UpAxis/FrontAxis/CoordAxis with signs) make up the
// file-to-output transform P = rigid * uniform scale. Joint translations are multiplied by
// `unit_scale`, and root joints get `to_output` (the rigid part) applied in front, so that world
// positions come out in metres, +Y up.

#include <string>
#include <unordered_map>
#include <vector>

#include <assimp/scene.h>

#include "core/result.hpp"
#include "core/skeleton.hpp"

namespace emotionize {

struct AssimpJoints {
  Skeleton skeleton; // names are the joint nodes' own; rest = bind pose where known, converted
  std::vector<std::vector<const aiNode*>> chains;    // per joint: helpers, then its own node
  std::unordered_map<const aiNode*, int> node_joint; // every chain node -> its joint
  std::vector<const aiNode*> mesh_holders;           // leaves carrying only skinned meshes
  float unit_scale = 1.0F;                           // file units -> metres
  Transform to_output;                               // rigid part of P (rotation, translation)
  std::string conversion_note;                       // what was applied, for MotionFile::notes
};

// `fbx` selects reading FBX's GlobalSettings from the scene's metadata.
[[nodiscard]] Result<AssimpJoints> assimpJoints(const aiScene& scene, bool fbx,
                                                const std::string& file);

// A file-unit local transform as an output local: translation scaled, and for a root joint
// `to_output` in front.
[[nodiscard]] Transform toOutputLocal(const AssimpJoints& joints, int joint, Transform local);

[[nodiscard]] glm::mat4 toGlm(const aiMatrix4x4& m);
// The node's transform relative to the scene's root node (the root's own transform excluded).
[[nodiscard]] aiMatrix4x4 belowRoot(const aiNode* node);

} // namespace emotionize
