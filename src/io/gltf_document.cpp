#include "io/gltf_document.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace emotionize {
namespace {

namespace tg = tinygltf;

template <class T> std::span<const unsigned char> asBytes(std::span<const T> values) {
  return {reinterpret_cast<const unsigned char*>(values.data()), values.size_bytes()};
}

int addAccessor(tg::Model& model, int view, int componentType, int type, size_t count) {
  tg::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = 0;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(std::move(accessor));
  return static_cast<int>(model.accessors.size()) - 1;
}

} // namespace

size_t GltfBuffer::append(std::span<const unsigned char> bytes, size_t residue) {
  const size_t offset = bytes_.size() + (residue % 4 + 4 - bytes_.size() % 4) % 4;
  bytes_.resize(offset, 0);
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
  return offset;
}

size_t GltfBuffer::appendZeros(size_t size) {
  const size_t offset = (bytes_.size() + 3) / 4 * 4;
  bytes_.resize(offset + size, 0);
  return offset;
}

int GltfBuffer::addView(size_t offset, size_t length, int target) {
  tg::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = length;
  view.target = target;
  model_.bufferViews.push_back(std::move(view));
  return static_cast<int>(model_.bufferViews.size()) - 1;
}

int GltfBuffer::addView(std::span<const unsigned char> bytes, int target) {
  return addView(append(bytes), bytes.size(), target);
}

int GltfBuffer::addFloatAccessor(int view, int type, size_t count) {
  return addAccessor(model_, view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, count);
}

int GltfBuffer::addFloats(std::span<const float> values, int type, Bounds bounds, int target) {
  const auto components = static_cast<size_t>(tg::GetNumComponentsInType(type));
  const size_t count = values.size() / components;
  const int index = addFloatAccessor(addView(asBytes(values), target), type, count);
  if (bounds == withMinMax) {
    tg::Accessor& accessor = model_.accessors[index];
    accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
    accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < values.size(); ++i) {
      const size_t c = i % components;
      accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
      accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
    }
  }
  return index;
}

int GltfBuffer::addJoints(std::span<const std::uint16_t> joints, int skinJointCount) {
  int view = 0;
  int componentType = 0;
  if (skinJointCount <= 256) {
    std::vector<std::uint8_t> packed(joints.size() * 4, 0);
    for (size_t v = 0; v < joints.size(); ++v) {
      packed[v * 4] = static_cast<std::uint8_t>(joints[v]);
    }
    view = addView(asBytes(std::span<const std::uint8_t>(packed)), TINYGLTF_TARGET_ARRAY_BUFFER);
    componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  } else {
    std::vector<std::uint16_t> packed(joints.size() * 4, 0);
    for (size_t v = 0; v < joints.size(); ++v) {
      packed[v * 4] = joints[v];
    }
    view = addView(asBytes(std::span<const std::uint16_t>(packed)), TINYGLTF_TARGET_ARRAY_BUFFER);
    componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  }
  return addAccessor(model_, view, componentType, TINYGLTF_TYPE_VEC4, joints.size());
}

int GltfBuffer::addIndices(std::span<const std::uint32_t> indices) {
  const std::uint32_t largest =
      indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end());
  int view = 0;
  int componentType = 0;
  if (largest < 65535) { // 65535 is the primitive-restart value
    std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
    view = addView(asBytes(std::span<const std::uint16_t>(narrow)),
                   TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  } else {
    view = addView(asBytes(indices), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }
  return addAccessor(model_, view, componentType, TINYGLTF_TYPE_SCALAR, indices.size());
}

void GltfBuffer::finish() {
  model_.buffers.clear();
  if (bytes_.empty()) {
    return;
  }
  bytes_.resize((bytes_.size() + 3) / 4 * 4, 0);
  tg::Buffer buffer;
  buffer.data = std::move(bytes_);
  model_.buffers.push_back(std::move(buffer));
}

Transform nodeTransform(const tg::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) {
      m[i / 4][i % 4] = static_cast<float>(node.matrix[i]);
    }
    return transformFromMatrix(m);
  }
  Transform t;
  if (node.translation.size() == 3) {
    t.translation =
        glm::vec3(glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {
    t.rotation = glm::normalize(
        quatFromXyzw({static_cast<float>(node.rotation[0]), static_cast<float>(node.rotation[1]),
                      static_cast<float>(node.rotation[2]), static_cast<float>(node.rotation[3])}));
  }
  if (node.scale.size() == 3) {
    t.scale = glm::vec3(glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return t;
}

void setNodeTransform(tg::Node& node, const Transform& t) {
  node.matrix.clear();
  node.translation.clear();
  node.rotation.clear();
  node.scale.clear();
  if (t.translation != glm::vec3(0.0F)) {
    node.translation = {t.translation.x, t.translation.y, t.translation.z};
  }
  if (t.rotation != glm::quat(1.0F, 0.0F, 0.0F, 0.0F)) {
    const std::array<float, 4> xyzw = quatToXyzw(t.rotation);
    node.rotation = {xyzw[0], xyzw[1], xyzw[2], xyzw[3]};
  }
  if (t.scale != glm::vec3(1.0F)) {
    node.scale = {t.scale.x, t.scale.y, t.scale.z};
  }
}

} // namespace emotionize
