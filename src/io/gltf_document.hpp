#pragma once
// Building blocks the glTF writer uses on a tinygltf::Model: one packed binary buffer that typed
// arrays are appended to (each as its own buffer view and accessor), and a node's own transform.
//
// Layout rules (what the Khronos validator checks): every buffer view starts on a 4-byte
// boundary (or keeps its original offset modulo 4, for views copied from a source document, so
// the accessors inside stay aligned); animation and skin data views carry no target and no
// byteStride; vertex attribute views target ARRAY_BUFFER and index views ELEMENT_ARRAY_BUFFER.

#include <cstdint>
#include <span>
#include <vector>

#include <tiny_gltf.h>

#include "core/transform.hpp"

namespace emotionize {

class GltfBuffer {
public:
  enum Bounds { withoutMinMax, withMinMax };

  explicit GltfBuffer(tinygltf::Model& model) : model_(model) {}

  [[nodiscard]] tinygltf::Model& model() { return model_; }

  // Appends bytes so that their offset is `residue` modulo 4; returns that offset.
  size_t append(std::span<const unsigned char> bytes, size_t residue = 0);
  // Appends bytes as a new buffer view of buffer 0 and returns the view's index.
  int addView(std::span<const unsigned char> bytes, int target = 0);

  // Float accessors of `type` (TINYGLTF_TYPE_SCALAR, VEC3, VEC4, MAT4), each in its own view.
  int addFloats(std::span<const float> values, int type, Bounds bounds, int target = 0);
  // JOINTS_0 with one joint per vertex (weight on component 0): UNSIGNED_BYTE when the skin
  // has at most 256 joints, else UNSIGNED_SHORT.
  int addJoints(std::span<const std::uint16_t> joints, int skinJointCount);
  // Triangle indices, UNSIGNED_SHORT when they fit, else UNSIGNED_INT.
  int addIndices(std::span<const std::uint32_t> indices);

  // Makes the packed bytes the document's only buffer (no buffer at all when nothing was added),
  // without a uri: a .glb carries it as its binary chunk, a .gltf as a data: URI.
  void finish();

private:
  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

// The node's local transform: its matrix decomposed, or its TRS with glTF's defaults.
[[nodiscard]] Transform nodeTransform(const tinygltf::Node& node);
// Writes `t` as TRS (identity parts left out) and drops any matrix.
void setNodeTransform(tinygltf::Node& node, const Transform& t);

} // namespace emotionize
