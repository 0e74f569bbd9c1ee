#pragma once
// The parsed glTF document a glTF input came from, kept whole so the writer can rewrite it with
// only the animations replaced (meshes, skins, materials, morph-target weights channels,
// extensions and extras survive untouched).
//
// Validity: readGltf() only hands out a GltfSource whose indices, counts and byte ranges passed
// validateGltf() (io/gltf_validate.hpp). joint_node and node_joint are inverse permutations:
// node_joint[joint_node[j]] == j for every clip joint j, and there is one clip joint per node
// (parents before children, depth-first from the roots in node order). A document built from
// FBX or Collada (io/fbx_document.hpp) also has nodes that only carry a skinned mesh: those have
// no clip joint (node_joint -1).

#include <vector>

#include <tiny_gltf.h>

namespace emotionize {

struct GltfSource {
  tinygltf::Model model;       // the whole parsed document, unchanged
  std::vector<int> joint_node; // clip joint index -> node index (every node, parents first)
  std::vector<int> node_joint; // node index -> clip joint index
  bool binary = false;         // read from .glb
};

} // namespace emotionize
