#include "io/gltf_validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include "io/gltf_accessor.hpp"

namespace emotionize {
namespace {

std::string at(const std::string& array, std::size_t index) {
  return array + "[" + std::to_string(index) + "]";
}

std::string typeName(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR: return "SCALAR";
  case TINYGLTF_TYPE_VEC2: return "VEC2";
  case TINYGLTF_TYPE_VEC3: return "VEC3";
  case TINYGLTF_TYPE_VEC4: return "VEC4";
  case TINYGLTF_TYPE_MAT2: return "MAT2";
  case TINYGLTF_TYPE_MAT3: return "MAT3";
  case TINYGLTF_TYPE_MAT4: return "MAT4";
  default: return "type " + std::to_string(type);
  }
}

std::string componentName(int componentType, bool normalized) {
  std::string name;
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE: name = "BYTE"; break;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: name = "UNSIGNED_BYTE"; break;
  case TINYGLTF_COMPONENT_TYPE_SHORT: name = "SHORT"; break;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: name = "UNSIGNED_SHORT"; break;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: name = "UNSIGNED_INT"; break;
  case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
  default: return "component type " + std::to_string(componentType);
  }
  return normalized ? "normalized " + name : name;
}

// offset + stride * (count - 1) + size <= limit, without overflowing.
bool fits(std::size_t offset, std::size_t count, std::size_t stride, std::size_t size,
          std::size_t limit) {
  if (offset > limit) {
    return false;
  }
  std::size_t room = limit - offset;
  if (count == 0) {
    return true;
  }
  if (size > room) {
    return false;
  }
  room -= size;
  return count - 1 == 0 || (stride != 0 && (count - 1) <= room / stride);
}

bool allFinite(const std::vector<double>& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) {
      return false;
    }
  }
  return true;
}

class Validator {
public:
  Validator(const tinygltf::Model& model, const std::string& file) : m_(model), file_(file) {}

  Status run() {
    for (std::size_t i = 0; i < m_.bufferViews.size(); ++i) {
      if (Status s = bufferView(i); !s)
        return s;
    }
    for (std::size_t i = 0; i < m_.accessors.size(); ++i) {
      if (Status s = accessor(i); !s)
        return s;
    }
    for (std::size_t i = 0; i < m_.meshes.size(); ++i) {
      if (Status s = mesh(i); !s)
        return s;
    }
    for (std::size_t i = 0; i < m_.nodes.size(); ++i) {
      if (Status s = node(i); !s)
        return s;
    }
    if (Status s = hierarchy(); !s)
      return s;
    for (std::size_t i = 0; i < m_.skins.size(); ++i) {
      if (Status s = skin(i); !s)
        return s;
    }
    for (std::size_t i = 0; i < m_.scenes.size(); ++i) {
      if (Status s = scene(i); !s) {
        return s;
      }
    }
    if (m_.defaultScene != -1) {
      if (Status s = index("scene", m_.defaultScene, m_.scenes.size(), "scene"); !s)
        return s;
    }
    for (std::size_t i = 0; i < m_.animations.size(); ++i) {
      if (Status s = animation(i); !s)
        return s;
    }
    return {};
  }

private:
  [[nodiscard]] Error fail(const std::string& path, std::string what) const {
    return gltfError(file_, path, std::move(what));
  }

  // An index into an array of `size` elements named `noun` ("accessor") held by `owner`.
  [[nodiscard]] Status index(const std::string& path, int value, std::size_t size,
                             const std::string& noun, const std::string& owner = "the file") const {
    if (value < 0 || static_cast<std::size_t>(value) >= size) {
      return fail(path, noun + " " + std::to_string(value) + " does not exist (" + owner + " has " +
                            std::to_string(size) + ")");
    }
    return {};
  }

  Status optionalIndex(const std::string& path, int value, std::size_t size,
                       const std::string& noun) const {
    return value == -1 ? Status{} : index(path, value, size, noun);
  }

  Status bufferView(std::size_t i) const {
    const tinygltf::BufferView& view = m_.bufferViews[i];
    const std::string path = at("bufferViews", i);
    if (Status s = index(path + ".buffer", view.buffer, m_.buffers.size(), "buffer"); !s) {
      return s;
    }
    const std::size_t bufferSize = m_.buffers[view.buffer].data.size();
    if (view.byteLength == 0) {
      return fail(path + ".byteLength", "expected at least 1 byte");
    }
    if (!fits(view.byteOffset, 1, 0, view.byteLength, bufferSize)) {
      return fail(path, "bytes " + std::to_string(view.byteOffset) + " + " +
                            std::to_string(view.byteLength) + " lie past the end of buffer " +
                            std::to_string(view.buffer) + " (" + std::to_string(bufferSize) +
                            " bytes)");
    }
    if (view.byteStride != 0 &&
        (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0)) {
      return fail(path + ".byteStride",
                  std::to_string(view.byteStride) + ", expected a multiple of 4 in [4, 252]");
    }
    return {};
  }

  std::size_t totalBufferBytes() const {
    std::size_t total = 0;
    for (const tinygltf::Buffer& buffer : m_.buffers) {
      total += buffer.data.size();
    }
    return total;
  }

  // A sparse indices/values array of `count` packed elements of `size` bytes.
  Status sparseArray(const std::string& path, int view, int offset, std::size_t count,
                     std::size_t size) const {
    if (Status s = index(path + ".bufferView", view, m_.bufferViews.size(), "buffer view"); !s) {
      return s;
    }
    if (offset < 0) {
      return fail(path + ".byteOffset", std::to_string(offset) + ", expected at least 0");
    }
    const std::size_t length = m_.bufferViews[view].byteLength;
    if (!fits(static_cast<std::size_t>(offset), count, size, size, length)) {
      return fail(path, std::to_string(count) + " elements of " + std::to_string(size) +
                            " bytes from byteOffset " + std::to_string(offset) +
                            " read past the end of buffer view " + std::to_string(view) + " (" +
                            std::to_string(length) + " bytes)");
    }
    return {};
  }

  Status accessor(std::size_t i) const {
    const tinygltf::Accessor& a = m_.accessors[i];
    const std::string path = at("accessors", i);
    if (componentSize(a.componentType) == 0) {
      return fail(path + ".componentType",
                  std::to_string(a.componentType) + " is not a glTF component type");
    }
    if (componentCount(a.type) == 0) {
      return fail(path + ".type", typeName(a.type) + " is not a glTF accessor type");
    }
    if (a.count == 0) {
      return fail(path + ".count", "expected at least 1 element");
    }
    const auto size = static_cast<std::size_t>(elementSize(a.componentType, a.type));
    if (a.bufferView == -1) {
      const std::size_t total = totalBufferBytes();
      if (!fits(0, a.count, size, size, total)) {
        return fail(path + ".count", std::to_string(a.count) + " elements of " +
                                         std::to_string(size) +
                                         " bytes are more than all buffers hold (" +
                                         std::to_string(total) + " bytes)");
      }
    } else {
      if (Status s =
              index(path + ".bufferView", a.bufferView, m_.bufferViews.size(), "buffer view");
          !s) {
        return s;
      }
      const tinygltf::BufferView& view = m_.bufferViews[a.bufferView];
      const std::size_t stride = accessorStride(m_, a);
      if (stride < size) {
        return fail(path, "byteStride " + std::to_string(stride) + " of buffer view " +
                              std::to_string(a.bufferView) + " is less than the element size " +
                              std::to_string(size));
      }
      if (!fits(a.byteOffset, a.count, stride, size, view.byteLength)) {
        return fail(path, std::to_string(a.count) + " elements of " + std::to_string(size) +
                              " bytes (stride " + std::to_string(stride) + ") from byteOffset " +
                              std::to_string(a.byteOffset) + " read past the end of buffer view " +
                              std::to_string(a.bufferView) + " (" +
                              std::to_string(view.byteLength) + " bytes)");
      }
    }
    if (!a.sparse.isSparse) {
      return {};
    }
    const auto& sparse = a.sparse;
    if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > a.count) {
      return fail(path + ".sparse.count", std::to_string(sparse.count) + ", expected 1 to " +
                                              std::to_string(a.count) + " (the accessor's count)");
    }
    const int indexType = sparse.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      return fail(path + ".sparse.indices.componentType",
                  componentName(indexType, false) +
                      ", expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    }
    const auto count = static_cast<std::size_t>(sparse.count);
    if (Status s = sparseArray(path + ".sparse.indices", sparse.indices.bufferView,
                               sparse.indices.byteOffset, count,
                               static_cast<std::size_t>(componentSize(indexType)));
        !s) {
      return s;
    }
    return sparseArray(path + ".sparse.values", sparse.values.bufferView, sparse.values.byteOffset,
                       count, size);
  }

  Status mesh(std::size_t i) const {
    const tinygltf::Mesh& mesh = m_.meshes[i];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string path = at(at("meshes", i) + ".primitives", p);
      for (const auto& [name, accessor] : primitive.attributes) {
        if (Status s =
                index(path + ".attributes." + name, accessor, m_.accessors.size(), "accessor");
            !s) {
          return s;
        }
      }
      for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
        for (const auto& [name, accessor] : primitive.targets[t]) {
          if (Status s = index(at(path + ".targets", t) + "." + name, accessor, m_.accessors.size(),
                               "accessor");
              !s) {
            return s;
          }
        }
      }
      if (Status s =
              optionalIndex(path + ".indices", primitive.indices, m_.accessors.size(), "accessor");
          !s) {
        return s;
      }
      if (Status s = optionalIndex(path + ".material", primitive.material, m_.materials.size(),
                                   "material");
          !s) {
        return s;
      }
    }
    return {};
  }

  Status vector(const std::string& path, const std::vector<double>& values,
                std::size_t length) const {
    if ((!values.empty() && values.size() != length) || !allFinite(values)) {
      return fail(path, "expected " + std::to_string(length) + " finite numbers");
    }
    return {};
  }

  Status node(std::size_t i) const {
    const tinygltf::Node& n = m_.nodes[i];
    const std::string path = at("nodes", i);
    for (std::size_t k = 0; k < n.children.size(); ++k) {
      const std::string childPath = at(path + ".children", k);
      if (Status s = index(childPath, n.children[k], m_.nodes.size(), "node"); !s)
        return s;
      if (static_cast<std::size_t>(n.children[k]) == i) {
        return fail(childPath, "node " + std::to_string(i) + " is listed as its own child");
      }
    }
    if (Status s = optionalIndex(path + ".mesh", n.mesh, m_.meshes.size(), "mesh"); !s)
      return s;
    if (Status s = optionalIndex(path + ".skin", n.skin, m_.skins.size(), "skin"); !s)
      return s;
    if (Status s = optionalIndex(path + ".camera", n.camera, m_.cameras.size(), "camera"); !s) {
      return s;
    }
    if (Status s = vector(path + ".translation", n.translation, 3); !s)
      return s;
    if (Status s = vector(path + ".rotation", n.rotation, 4); !s)
      return s;
    if (Status s = vector(path + ".scale", n.scale, 3); !s)
      return s;
    if (Status s = vector(path + ".matrix", n.matrix, 16); !s)
      return s;
    if (!n.rotation.empty() && n.rotation[0] == 0.0 && n.rotation[1] == 0.0 &&
        n.rotation[2] == 0.0 && n.rotation[3] == 0.0) {
      return fail(path + ".rotation", "a zero quaternion is not a rotation");
    }
    return {};
  }

  // Every node has at most one parent and every node is reachable from a root. Fills parent_
  // for scene(). Checks child indices itself rather than rely on node() having run first.
  Status hierarchy() {
    std::vector<int>& parent = parent_;
    parent.assign(m_.nodes.size(), -1);
    for (std::size_t i = 0; i < m_.nodes.size(); ++i) {
      const std::vector<int>& children = m_.nodes[i].children;
      for (std::size_t k = 0; k < children.size(); ++k) {
        if (Status s =
                index(at(at("nodes", i) + ".children", k), children[k], m_.nodes.size(), "node");
            !s) {
          return s;
        }
        int& p = parent[children[k]];
        if (p != -1) {
          return fail(at(at("nodes", i) + ".children", k),
                      "node " + std::to_string(children[k]) + " already has parent node " +
                          std::to_string(p) + "; a node has at most one parent");
        }
        p = static_cast<int>(i);
      }
    }
    // With one parent each, a node on a cycle is one whose parent chain never reaches a root.
    std::vector<char> state(m_.nodes.size(), 0); // 0 unknown, 1 on the current walk, 2 rooted
    for (std::size_t start = 0; start < m_.nodes.size(); ++start) {
      std::vector<int> walk;
      int n = static_cast<int>(start);
      while (n != -1 && state[n] == 0) {
        state[n] = 1;
        walk.push_back(n);
        n = parent[n];
      }
      if (n != -1 && state[n] == 1) {
        return fail(at("nodes", n) + ".children",
                    "node " + std::to_string(n) +
                        " is its own ancestor (the node hierarchy has a cycle)");
      }
      for (const int w : walk) {
        state[w] = 2;
      }
    }
    return {};
  }

  // A scene lists root nodes (each node belongs to at most one tree); uses hierarchy()'s
  // parents, so the check is linear in the scene's nodes.
  Status scene(std::size_t i) const {
    const std::vector<int>& nodes = m_.scenes[i].nodes;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const std::string path = at(at("scenes", i) + ".nodes", k);
      if (Status s = index(path, nodes[k], m_.nodes.size(), "node"); !s) {
        return s;
      }
      if (const int parent = parent_[nodes[k]]; parent != -1) {
        return fail(path, "node " + std::to_string(nodes[k]) + " is a child of node " +
                              std::to_string(parent) + "; a scene lists root nodes");
      }
    }
    return {};
  }

  Status skin(std::size_t i) const {
    const tinygltf::Skin& skin = m_.skins[i];
    const std::string path = at("skins", i);
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
      if (Status s = index(at(path + ".joints", k), skin.joints[k], m_.nodes.size(), "node"); !s) {
        return s;
      }
    }
    if (Status s = optionalIndex(path + ".skeleton", skin.skeleton, m_.nodes.size(), "node"); !s) {
      return s;
    }
    if (skin.inverseBindMatrices == -1) {
      return {};
    }
    const std::string ibm = path + ".inverseBindMatrices";
    if (Status s = index(ibm, skin.inverseBindMatrices, m_.accessors.size(), "accessor"); !s) {
      return s;
    }
    const tinygltf::Accessor& a = m_.accessors[skin.inverseBindMatrices];
    if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      return fail(ibm, "accessor " + std::to_string(skin.inverseBindMatrices) + " is " +
                           typeName(a.type) + " " + componentName(a.componentType, a.normalized) +
                           ", expected MAT4 FLOAT");
    }
    if (a.count < skin.joints.size()) {
      return fail(ibm, "accessor " + std::to_string(skin.inverseBindMatrices) + " has " +
                           std::to_string(a.count) + " elements, expected at least " +
                           std::to_string(skin.joints.size()) + " (one per joint)");
    }
    return {};
  }

  Status sampler(const std::string& path, const tinygltf::AnimationSampler& s) const {
    if (s.interpolation != "LINEAR" && s.interpolation != "STEP" &&
        s.interpolation != "CUBICSPLINE") {
      return fail(path + ".interpolation",
                  "'" + s.interpolation + "', expected LINEAR, STEP or CUBICSPLINE");
    }
    if (Status st = index(path + ".input", s.input, m_.accessors.size(), "accessor"); !st) {
      return st;
    }
    if (Status st = index(path + ".output", s.output, m_.accessors.size(), "accessor"); !st) {
      return st;
    }
    const tinygltf::Accessor& input = m_.accessors[s.input];
    if (input.type != TINYGLTF_TYPE_SCALAR ||
        input.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      return fail(path + ".input", "accessor " + std::to_string(s.input) + " is " +
                                       typeName(input.type) + " " +
                                       componentName(input.componentType, input.normalized) +
                                       ", expected SCALAR FLOAT (key times in seconds)");
    }
    if (s.interpolation == "CUBICSPLINE" && input.count < 2) {
      return fail(path + ".input", "accessor " + std::to_string(s.input) +
                                       " has 1 key, expected at least 2 for CUBICSPLINE");
    }
    return {};
  }

  // The output accessor's type for a channel's path, and its count for the sampler's keys.
  Status output(const std::string& path, const tinygltf::AnimationSampler& s,
                const tinygltf::AnimationChannel& channel) const {
    const tinygltf::Accessor& out = m_.accessors[s.output];
    const std::string& target = channel.target_path;
    const int c = out.componentType;
    const bool isFloat = c == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool isNormalized = out.normalized && c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    bool typeOk = false;
    std::string expected;
    std::size_t perKey = 1;
    std::string perKeyText = "one per key";
    if (target == "translation" || target == "scale") {
      typeOk = out.type == TINYGLTF_TYPE_VEC3 && isFloat;
      expected = "VEC3 FLOAT";
    } else if (target == "rotation") {
      typeOk = out.type == TINYGLTF_TYPE_VEC4 && (isFloat || isNormalized);
      expected = "VEC4 FLOAT or normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT";
    } else {
      typeOk = out.type == TINYGLTF_TYPE_SCALAR && (isFloat || isNormalized);
      expected = "SCALAR FLOAT or normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT";
      const tinygltf::Node& node = m_.nodes[channel.target_node];
      perKey = node.mesh >= 0 && !m_.meshes[node.mesh].primitives.empty()
                   ? m_.meshes[node.mesh].primitives[0].targets.size()
                   : 0;
      perKeyText = std::to_string(perKey) + " morph target weights per key";
    }
    if (!typeOk) {
      return fail(path, "accessor " + std::to_string(s.output) + " is " + typeName(out.type) + " " +
                            componentName(c, out.normalized) + ", expected " + expected + " for " +
                            target);
    }
    if (s.interpolation == "CUBICSPLINE") {
      perKey *= 3;
      perKeyText = perKey == 3 ? "three per key: in-tangent, value, out-tangent"
                               : perKeyText + ", times three: in-tangent, value, out-tangent";
    }
    const std::size_t keys = m_.accessors[s.input].count;
    if (perKey == 0 || out.count != keys * perKey) {
      return fail(path, "accessor " + std::to_string(s.output) + " has " +
                            std::to_string(out.count) + " elements, expected " +
                            std::to_string(keys * perKey) + " (" + perKeyText + ")");
    }
    return {};
  }

  Status animation(std::size_t a) const {
    const tinygltf::Animation& animation = m_.animations[a];
    const std::string path = at("animations", a);
    for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
      if (Status st = sampler(at(path + ".samplers", s), animation.samplers[s]); !st)
        return st;
    }
    std::map<std::pair<int, std::string>, std::size_t> animated; // (node, path) -> channel
    for (std::size_t c = 0; c < animation.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = animation.channels[c];
      const std::string channelPath = at(path + ".channels", c);
      if (Status st = index(channelPath + ".sampler", channel.sampler, animation.samplers.size(),
                            "sampler", path);
          !st) {
        return st;
      }
      if (channel.target_node == -1) {
        continue; // the spec allows channels whose target an extension defines
      }
      if (Status st =
              index(channelPath + ".target.node", channel.target_node, m_.nodes.size(), "node");
          !st) {
        return st;
      }
      const std::string& target = channel.target_path;
      if (target != "translation" && target != "rotation" && target != "scale" &&
          target != "weights") {
        return fail(channelPath + ".target.path",
                    "'" + target + "', expected translation, rotation, scale or weights");
      }
      const auto [it, fresh] = animated.emplace(std::make_pair(channel.target_node, target), c);
      if (!fresh) {
        return fail(channelPath + ".target", "node " + std::to_string(channel.target_node) + " " +
                                                 target + " is already animated by " +
                                                 at("channels", it->second));
      }
      const std::string outputPath = at(path + ".samplers", channel.sampler) + ".output";
      if (Status st = output(outputPath, animation.samplers[channel.sampler], channel); !st) {
        return st;
      }
    }
    return {};
  }

  const tinygltf::Model& m_;
  const std::string& file_;
  std::vector<int> parent_; // of each node, -1 for roots; filled by hierarchy()
};

} // namespace

Error gltfError(const std::string& file, const std::string& jsonPath, std::string what) {
  return Error{file + ": " + jsonPath, std::move(what)};
}

Status validateGltf(const tinygltf::Model& model, const std::string& file) {
  return Validator(model, file).run();
}

} // namespace emotionize
