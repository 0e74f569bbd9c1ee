#include "io/gltf_accessor.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace emotionize {
namespace {

template <class T> T load(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T)); // buffers need not be aligned for T
  return value;
}

float decodeComponent(const unsigned char* bytes, int componentType, bool normalized) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE: {
    const auto c = static_cast<float>(load<std::int8_t>(bytes));
    return normalized ? std::max(c / 127.0F, -1.0F) : c;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
    const auto c = static_cast<float>(load<std::uint8_t>(bytes));
    return normalized ? c / 255.0F : c;
  }
  case TINYGLTF_COMPONENT_TYPE_SHORT: {
    const auto c = static_cast<float>(load<std::int16_t>(bytes));
    return normalized ? std::max(c / 32767.0F, -1.0F) : c;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
    const auto c = static_cast<float>(load<std::uint16_t>(bytes));
    return normalized ? c / 65535.0F : c;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return static_cast<float>(load<std::uint32_t>(bytes));
  default: return load<float>(bytes);
  }
}

std::size_t decodeIndex(const unsigned char* bytes, int componentType) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load<std::uint8_t>(bytes);
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<std::uint16_t>(bytes);
  default: return load<std::uint32_t>(bytes);
  }
}

const unsigned char* viewData(const tinygltf::Model& model, int view, std::size_t offset) {
  const tinygltf::BufferView& bufferView = model.bufferViews[view];
  return model.buffers[bufferView.buffer].data.data() + bufferView.byteOffset + offset;
}

// Decodes `count` elements, `stride` bytes apart from `data`, into out (components per element).
void decodeElements(const unsigned char* data, std::size_t stride, std::size_t count,
                    const tinygltf::Accessor& accessor, int components, float* out) {
  const int size = componentSize(accessor.componentType);
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned char* element = data + i * stride;
    for (int c = 0; c < components; ++c) {
      out[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
          decodeComponent(element + c * size, accessor.componentType, accessor.normalized);
    }
  }
}

} // namespace

int componentSize(int componentType) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
  case TINYGLTF_COMPONENT_TYPE_SHORT:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
  case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
  default: return 0;
  }
}

int componentCount(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR: return 1;
  case TINYGLTF_TYPE_VEC2: return 2;
  case TINYGLTF_TYPE_VEC3: return 3;
  case TINYGLTF_TYPE_VEC4: return 4;
  case TINYGLTF_TYPE_MAT2: return 4;
  case TINYGLTF_TYPE_MAT3: return 9;
  case TINYGLTF_TYPE_MAT4: return 16;
  default: return 0;
  }
}

int elementSize(int componentType, int type) {
  const int size = componentSize(componentType);
  const int count = componentCount(type);
  const bool matrix =
      type == TINYGLTF_TYPE_MAT2 || type == TINYGLTF_TYPE_MAT3 || type == TINYGLTF_TYPE_MAT4;
  if (!matrix || size == 4) {
    return size * count;
  }
  const int rows = type == TINYGLTF_TYPE_MAT2 ? 2 : (type == TINYGLTF_TYPE_MAT3 ? 3 : 4);
  const int column = (rows * size + 3) / 4 * 4;
  return rows * column;
}

std::size_t accessorStride(const tinygltf::Model& model, const tinygltf::Accessor& accessor) {
  const std::size_t viewStride =
      accessor.bufferView >= 0 ? model.bufferViews[accessor.bufferView].byteStride : 0;
  return viewStride != 0
             ? viewStride
             : static_cast<std::size_t>(elementSize(accessor.componentType, accessor.type));
}

Result<AccessorFloats> readAccessorFloats(const tinygltf::Model& model, int index,
                                          const std::string& where) {
  const tinygltf::Accessor& accessor = model.accessors[index];
  const int components = componentCount(accessor.type);
  if (components > 4) {
    return Error{where,
                 "accessor " + std::to_string(index) + " is a matrix, expected SCALAR or VEC"};
  }
  AccessorFloats out;
  out.components = components;
  out.values.assign(accessor.count * static_cast<std::size_t>(components), 0.0F);
  if (accessor.bufferView >= 0) {
    decodeElements(viewData(model, accessor.bufferView, accessor.byteOffset),
                   accessorStride(model, accessor), accessor.count, accessor, components,
                   out.values.data());
  }
  if (!accessor.sparse.isSparse) {
    return out;
  }
  const auto& sparse = accessor.sparse;
  const auto sparseCount = static_cast<std::size_t>(sparse.count);
  const unsigned char* indices = viewData(model, sparse.indices.bufferView,
                                          static_cast<std::size_t>(sparse.indices.byteOffset));
  const int indexSize = componentSize(sparse.indices.componentType);
  std::vector<float> values(sparseCount * static_cast<std::size_t>(components));
  decodeElements(
      viewData(model, sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset)),
      static_cast<std::size_t>(elementSize(accessor.componentType, accessor.type)), sparseCount,
      accessor, components, values.data());
  for (std::size_t k = 0; k < sparseCount; ++k) {
    const std::size_t target = decodeIndex(indices + k * static_cast<std::size_t>(indexSize),
                                           sparse.indices.componentType);
    if (target >= accessor.count) {
      return Error{where, "sparse index " + std::to_string(k) + " of accessor " +
                              std::to_string(index) + " is " + std::to_string(target) +
                              ", expected less than its count " + std::to_string(accessor.count)};
    }
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(k * components), components,
                out.values.begin() + static_cast<std::ptrdiff_t>(target * components));
  }
  return out;
}

} // namespace emotionize
