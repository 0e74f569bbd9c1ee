#pragma once
// Reading glTF accessor data as floats.
//
// Layout: element i, component c is read from
//   buffer[view.byteOffset + accessor.byteOffset + i * stride + c * componentSize]
// where stride is the view's byteStride, or the packed element size when it is 0. Integer
// components marked `normalized` decode per the glTF 2.0 spec (signed: max(c / 127, -1) for
// bytes and max(c / 32767, -1) for shorts; unsigned: c / 255, c / 65535); other integers keep
// their value. Sparse accessors start from the bufferView data (or zeros without one) and then
// replace the listed elements.
//
// Validity: call only on a model that passed validateGltf() (io/gltf_validate.hpp), which
// checks every byte range read here. What only the data can show (a sparse index past the
// accessor's count) is an Error naming `where`.

#include <cstddef>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/result.hpp"

namespace emotionize {

// Decoded accessor contents, element-major: values[i * components + c].
struct AccessorFloats {
  int components = 0;
  std::vector<float> values;

  [[nodiscard]] std::size_t count() const {
    return components == 0 ? 0 : values.size() / static_cast<std::size_t>(components);
  }
  [[nodiscard]] const float* element(std::size_t i) const {
    return values.data() + i * static_cast<std::size_t>(components);
  }
};

// Bytes of one component of a TINYGLTF_COMPONENT_TYPE_* that glTF allows, or 0.
[[nodiscard]] int componentSize(int componentType);
// Components per element of a TINYGLTF_TYPE_* (SCALAR 1 ... MAT4 16), or 0.
[[nodiscard]] int componentCount(int type);
// Bytes of one element in a buffer, with the column padding glTF requires for matrices of
// 1- and 2-byte components (each column starts on a 4-byte boundary). 0 for unknown types.
[[nodiscard]] int elementSize(int componentType, int type);
// Bytes from one element to the next: the view's byteStride, or the element size when the
// view has none (or the accessor has no view).
[[nodiscard]] std::size_t accessorStride(const tinygltf::Model& model,
                                         const tinygltf::Accessor& accessor);

// Reads a SCALAR or VECn accessor. `where` is the error location prefix
// ("rig.gltf: animations[0].samplers[1].output").
[[nodiscard]] Result<AccessorFloats> readAccessorFloats(const tinygltf::Model& model, int index,
                                                        const std::string& where);

} // namespace emotionize
