#pragma once
// Building blocks the glTF writer uses on a tinygltf::Model: one packed binary buffer that typed
// arrays are appended to (each as its own buffer view and accessor), and a node's own transform.
//
// Layout rules (what the Khronos validator checks): every buffer view starts on a 4-byte
// boundary (or keeps its original offset modulo 4, for views copied from a source document, so
// the accessors inside stay aligned); animation and skin data views carry no target and no
// byteStride; vertex attribute views target ARRAY_BUFFER and index views ELEMENT_ARRAY_BUFFER.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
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

  // Room for `bytes` more bytes, so that appending them moves nothing already written; grows
  // geometrically, since reserving exactly size() + bytes once per animation would copy the
  // whole buffer each time (quadratic in the animation count).
  void reserve(size_t bytes) {
    if (bytes_.size() + bytes > bytes_.capacity()) {
      bytes_.reserve(std::max(bytes_.size() + bytes, 2 * bytes_.capacity()));
    }
  }

  // Float accessors of `type` (TINYGLTF_TYPE_SCALAR, VEC3, VEC4, MAT4), each in its own view.
  int addFloats(std::span<const float> values, int type, Bounds bounds, int target = 0);
  // The same without min/max or target, for `count` elements that element(i) gives as
  // std::array<float, 3> (VEC3) or std::array<float, 4> (VEC4): each is written straight into
  // the buffer, with no array of all values in between.
  template <class Element> int addFloats(size_t count, Element element);
  // JOINTS_0 with one joint per vertex (weight on component 0): UNSIGNED_BYTE when the skin
  // has at most 256 joints, else UNSIGNED_SHORT.
  int addJoints(std::span<const std::uint16_t> joints, int skinJointCount);
  // Triangle indices, UNSIGNED_SHORT when they fit, else UNSIGNED_INT.
  int addIndices(std::span<const std::uint32_t> indices);

  // Makes the packed bytes the document's only buffer (no buffer at all when nothing was added),
  // without a uri: a .glb carries it as its binary chunk, a .gltf as a data: URI.
  void finish();

private:
  // Appends `size` zero bytes at a 4-byte boundary; returns their offset.
  size_t appendZeros(size_t size);
  // A view of bytes already appended, and a float accessor over all of it.
  int addView(size_t offset, size_t length, int target);
  int addFloatAccessor(int view, int type, size_t count);

  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

template <class Element> int GltfBuffer::addFloats(size_t count, Element element) {
  using Value = decltype(element(size_t{0}));
  constexpr size_t components = std::tuple_size_v<Value>;
  static_assert(components == 3 || components == 4);
  const size_t offset = appendZeros(count * sizeof(Value));
  unsigned char* out = bytes_.data() + offset;
  for (size_t i = 0; i < count; ++i) {
    const Value value = element(i);
    std::memcpy(out + i * sizeof(Value), value.data(), sizeof(Value));
  }
  const int view = addView(offset, count * sizeof(Value), 0);
  return addFloatAccessor(view, components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, count);
}

// The node's local transform: its matrix decomposed, or its TRS with glTF's defaults.
[[nodiscard]] Transform nodeTransform(const tinygltf::Node& node);
// Writes `t` as TRS (identity parts left out) and drops any matrix.
void setNodeTransform(tinygltf::Node& node, const Transform& t);

} // namespace emotionize
