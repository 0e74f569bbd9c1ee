#include "io/fbx_document.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <span>

#include <assimp/material.h>

#include "io/gltf_document.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
namespace tg = tinygltf;

constexpr int kInfluences = 4;
constexpr std::uint32_t kWeightOne = 65535;

template <class T> std::span<const unsigned char> asBytes(const std::vector<T>& values) {
  return {reinterpret_cast<const unsigned char*>(values.data()), values.size() * sizeof(T)};
}

int addAccessor(tg::Model& model, int view, int componentType, int type, std::size_t count,
                bool normalized) {
  tg::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  accessor.normalized = normalized;
  model.accessors.push_back(std::move(accessor));
  return static_cast<int>(model.accessors.size()) - 1;
}

// Nodes carrying meshes, found once: mesh index -> node.
std::vector<const aiNode*> meshHolders(const aiScene& scene) {
  std::vector<const aiNode*> holder(scene.mNumMeshes, nullptr);
  std::vector<const aiNode*> stack{scene.mRootNode};
  while (!stack.empty()) {
    const aiNode* node = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      if (holder[node->mMeshes[i]] == nullptr) {
        holder[node->mMeshes[i]] = node;
      }
    }
    stack.insert(stack.end(), node->mChildren, node->mChildren + node->mNumChildren);
  }
  return holder;
}

std::optional<std::string> mimeTypeOf(std::string extension) {
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "png") {
    return "image/png";
  }
  if (extension == "jpg" || extension == "jpeg") {
    return "image/jpeg";
  }
  return std::nullopt;
}

class DocumentBuilder {
public:
  DocumentBuilder(const aiScene& scene, const AssimpJoints& joints, const fs::path& input)
      : scene_(scene), joints_(joints), folder_(input.parent_path()), buffer_(model_) {}

  Result<FbxDocument> build() {
    FbxDocument out;
    addJointNodes();
    const std::vector<const aiNode*> holder = meshHolders(scene_);
    // Skinned meshes grouped by the node that carries them (one skin per such node).
    std::map<const aiNode*, std::vector<unsigned>> skinned;
    std::map<int, std::vector<unsigned>> rigid; // joint -> meshes riding on it
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      const aiMesh& mesh = *scene_.mMeshes[m];
      if (holder[m] == nullptr || (mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) {
        continue;
      }
      if (mesh.mNumBones > 0) {
        skinned[holder[m]].push_back(m);
      } else if (const auto it = joints_.node_joint.find(holder[m]);
                 it != joints_.node_joint.end()) {
        rigid[it->second].push_back(m);
      }
    }
    if (skinned.empty() && rigid.empty()) {
      out.notes.push_back("the file has no mesh to carry; the procedural body is drawn");
      return out;
    }
    for (const auto& [node, meshes] : skinned) {
      if (Status s = addSkinnedNode(node, meshes); !s) {
        out.notes.push_back(s.error().what + "; the procedural body is drawn instead");
        return out;
      }
    }
    for (const auto& [joint, meshes] : rigid) {
      const aiMatrix4x4 jointWorld = belowRoot(joints_.chains[joint].back());
      aiMatrix4x4 inverse = jointWorld;
      inverse.Inverse();
      model_.nodes[joint].mesh =
          addMesh(meshes, nullptr, [&](unsigned m) { return inverse * belowRoot(holder[m]); });
    }
    model_.asset.version = "2.0";
    model_.asset.generator = "emotionize (FBX or Collada read with Assimp)";
    buffer_.finish();
    auto source = std::make_shared<GltfSource>();
    source->model = std::move(model_);
    for (int j = 0; j < joints_.skeleton.size(); ++j) {
      source->joint_node.push_back(j);
    }
    source->node_joint.assign(source->model.nodes.size(), -1);
    for (int j = 0; j < joints_.skeleton.size(); ++j) {
      source->node_joint[j] = j;
    }
    out.notes.insert(out.notes.end(), notes_.begin(), notes_.end());
    out.source = std::move(source);
    return out;
  }

private:
  void addJointNodes() {
    tg::Scene scene;
    for (int j = 0; j < joints_.skeleton.size(); ++j) {
      tg::Node node;
      node.name = joints_.skeleton.names[j];
      setNodeTransform(node, joints_.skeleton.rest[j]);
      model_.nodes.push_back(std::move(node));
      const int parent = joints_.skeleton.parents[j];
      if (parent < 0) {
        scene.nodes.push_back(j);
      } else {
        model_.nodes[parent].children.push_back(j);
      }
    }
    model_.scenes.push_back(std::move(scene));
    model_.defaultScene = 0;
  }

  struct Skin {
    std::vector<int> joints;             // skin index -> clip joint
    std::map<std::string, int> boneSkin; // bone name -> skin index
  };

  Status addSkinnedNode(const aiNode* holder, const std::vector<unsigned>& meshes) {
    Skin skin;
    std::vector<float> inverseBinds;
    for (const unsigned m : meshes) {
      const aiMesh& mesh = *scene_.mMeshes[m];
      for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const aiBone& bone = *mesh.mBones[b];
        const std::string name = bone.mName.C_Str();
        if (skin.boneSkin.count(name) != 0) {
          continue;
        }
        const aiNode* node = scene_.mRootNode->FindNode(bone.mName);
        const auto it = node == nullptr ? joints_.node_joint.end() : joints_.node_joint.find(node);
        if (it == joints_.node_joint.end()) {
          return Error{"", "mesh '" + std::string(mesh.mName.C_Str()) + "' is skinned to bone '" +
                               name + "', which is no joint of the skeleton"};
        }
        skin.boneSkin[name] = static_cast<int>(skin.joints.size());
        skin.joints.push_back(it->second);
        glm::mat4 inverseBind = toGlm(bone.mOffsetMatrix);
        inverseBind[3] = glm::vec4(glm::vec3(inverseBind[3]) * joints_.unit_scale, 1.0F);
        const float* values = &inverseBind[0][0];
        inverseBinds.insert(inverseBinds.end(), values, values + 16);
      }
    }
    tg::Skin gltfSkin;
    gltfSkin.name = holder->mName.C_Str();
    gltfSkin.joints = skin.joints;
    gltfSkin.inverseBindMatrices = buffer_.addFloats(std::span<const float>(inverseBinds),
                                                     TINYGLTF_TYPE_MAT4, GltfBuffer::withoutMinMax);
    model_.skins.push_back(std::move(gltfSkin));
    tg::Node node;
    node.name = holder->mName.C_Str();
    node.skin = static_cast<int>(model_.skins.size()) - 1;
    node.mesh = addMesh(meshes, &skin, [](unsigned) { return aiMatrix4x4(); });
    model_.nodes.push_back(std::move(node));
    model_.scenes[0].nodes.push_back(static_cast<int>(model_.nodes.size()) - 1);
    return {};
  }

  // One glTF mesh with a primitive per Assimp mesh; `place(m)` maps mesh m's vertices into the
  // space of the node the glTF mesh goes on (file units).
  template <class Place>
  int addMesh(const std::vector<unsigned>& meshes, const Skin* skin, Place place) {
    tg::Mesh gltfMesh;
    gltfMesh.name = scene_.mMeshes[meshes.front()]->mName.C_Str();
    for (const unsigned m : meshes) {
      gltfMesh.primitives.push_back(addPrimitive(*scene_.mMeshes[m], skin, place(m)));
    }
    model_.meshes.push_back(std::move(gltfMesh));
    return static_cast<int>(model_.meshes.size()) - 1;
  }

  tg::Primitive addPrimitive(const aiMesh& mesh, const Skin* skin, const aiMatrix4x4& place) {
    const std::size_t count = mesh.mNumVertices;
    const glm::mat4 placeM = toGlm(place);
    const glm::mat3 normalM = glm::transpose(glm::inverse(glm::mat3(placeM)));
    std::vector<float> positions;
    std::vector<float> normals;
    positions.reserve(3 * count);
    for (std::size_t v = 0; v < count; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const glm::vec3 placed =
          glm::vec3(placeM * glm::vec4(p.x, p.y, p.z, 1.0F)) * joints_.unit_scale;
      positions.insert(positions.end(), {placed.x, placed.y, placed.z});
      if (mesh.mNormals != nullptr) {
        const aiVector3D& n = mesh.mNormals[v];
        glm::vec3 normal = normalM * glm::vec3(n.x, n.y, n.z);
        const float length = glm::length(normal);
        normal = length > 0.0F && std::isfinite(length) ? normal / length : glm::vec3(0, 1, 0);
        normals.insert(normals.end(), {normal.x, normal.y, normal.z});
      }
    }
    tg::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] =
        buffer_.addFloats(std::span<const float>(positions), TINYGLTF_TYPE_VEC3,
                          GltfBuffer::withMinMax, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (!normals.empty()) {
      primitive.attributes["NORMAL"] =
          buffer_.addFloats(std::span<const float>(normals), TINYGLTF_TYPE_VEC3,
                            GltfBuffer::withoutMinMax, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    if (mesh.mTextureCoords[0] != nullptr) {
      std::vector<float> uvs;
      uvs.reserve(2 * count);
      for (std::size_t v = 0; v < count; ++v) {
        uvs.insert(uvs.end(), {mesh.mTextureCoords[0][v].x, mesh.mTextureCoords[0][v].y});
      }
      primitive.attributes["TEXCOORD_0"] =
          buffer_.addFloats(std::span<const float>(uvs), TINYGLTF_TYPE_VEC2,
                            GltfBuffer::withoutMinMax, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    if (skin != nullptr) {
      addInfluences(mesh, *skin, primitive);
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * static_cast<std::size_t>(mesh.mNumFaces));
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      if (mesh.mFaces[f].mNumIndices == 3) {
        indices.insert(indices.end(), mesh.mFaces[f].mIndices, mesh.mFaces[f].mIndices + 3);
      }
    }
    primitive.indices = buffer_.addIndices(indices);
    primitive.material = material(mesh.mMaterialIndex, mesh.mTextureCoords[0] != nullptr);
    return primitive;
  }

  // The four largest influences per vertex as joints and weights summing to exactly 65535.
  void addInfluences(const aiMesh& mesh, const Skin& skin, tg::Primitive& primitive) {
    const std::size_t count = mesh.mNumVertices;
    std::vector<std::vector<std::pair<float, int>>> influences(count);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const int joint = skin.boneSkin.at(bone.mName.C_Str());
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const aiVertexWeight& weight = bone.mWeights[w];
        if (weight.mVertexId < count && weight.mWeight > 0.0F && std::isfinite(weight.mWeight)) {
          influences[weight.mVertexId].emplace_back(weight.mWeight, joint);
        }
      }
    }
    std::vector<std::uint16_t> jointData(count * kInfluences, 0);
    std::vector<std::uint16_t> weightData(count * kInfluences, 0);
    for (std::size_t v = 0; v < count; ++v) {
      auto& list = influences[v];
      std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
      });
      if (list.size() > kInfluences) {
        list.resize(kInfluences);
      }
      if (list.empty()) {
        list.emplace_back(1.0F, 0); // an unweighted vertex follows the skin's first joint
      }
      float total = 0.0F;
      for (const auto& [weight, joint] : list) {
        total += weight;
      }
      std::uint32_t given = 0;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const auto share =
            i + 1 == list.size()
                ? kWeightOne - given
                : static_cast<std::uint32_t>(std::lround(list[i].first / total * kWeightOne));
        const std::uint32_t clamped = std::min(share, kWeightOne - given);
        given += clamped;
        jointData[v * kInfluences + i] = static_cast<std::uint16_t>(list[i].second);
        weightData[v * kInfluences + i] = static_cast<std::uint16_t>(clamped);
      }
    }
    const int jointsView = buffer_.addView(asBytes(jointData), TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["JOINTS_0"] =
        addAccessor(model_, jointsView, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                    count, false);
    const int weightsView = buffer_.addView(asBytes(weightData), TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["WEIGHTS_0"] =
        addAccessor(model_, weightsView, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                    count, true);
  }

  // The glTF material for Assimp material `index`, added on first use; for a mesh without
  // texture coordinates one without its texture (a texture needs them).
  int material(unsigned index, bool textured) {
    if (const auto it = materials_.find({index, textured}); it != materials_.end()) {
      return it->second;
    }
    const aiMaterial& source = *scene_.mMaterials[index];
    tg::Material material;
    material.name = source.GetName().C_Str();
    aiColor4D colour(1.0F, 1.0F, 1.0F, 1.0F);
    if (source.Get(AI_MATKEY_BASE_COLOR, colour) != AI_SUCCESS) {
      source.Get(AI_MATKEY_COLOR_DIFFUSE, colour);
    }
    float opacity = 1.0F;
    if (source.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity >= 0.0F && opacity < 1.0F) {
      colour.a = opacity;
    }
    const auto unit = [](float v) { return std::isfinite(v) ? std::clamp(v, 0.0F, 1.0F) : 1.0F; };
    material.pbrMetallicRoughness.baseColorFactor = {unit(colour.r), unit(colour.g), unit(colour.b),
                                                     unit(colour.a)};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    if (colour.a < 1.0F) {
      material.alphaMode = "BLEND";
    }
    int twoSided = 0;
    material.doubleSided = source.Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS && twoSided != 0;
    if (const std::optional<int> texture = textured ? baseColourTexture(source) : std::nullopt) {
      material.pbrMetallicRoughness.baseColorTexture.index = *texture;
    }
    model_.materials.push_back(std::move(material));
    const int gltfIndex = static_cast<int>(model_.materials.size()) - 1;
    materials_[{index, textured}] = gltfIndex;
    return gltfIndex;
  }

  std::optional<int> baseColourTexture(const aiMaterial& source) {
    aiString path;
    if (source.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
        source.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS) {
      return std::nullopt;
    }
    const std::string reference = path.C_Str();
    std::vector<unsigned char> bytes;
    std::optional<std::string> mimeType;
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(path.C_Str())) {
      if (embedded->mHeight == 0) { // compressed: mWidth bytes of an image file
        const auto* data = reinterpret_cast<const unsigned char*>(embedded->pcData);
        bytes.assign(data, data + embedded->mWidth);
        mimeType = mimeTypeOf(embedded->achFormatHint);
      }
    } else if (std::optional<fs::path> file = textureFile(reference)) {
      std::ifstream in(*file, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      mimeType = mimeTypeOf(file->extension().string().substr(1));
    }
    if (bytes.empty() || !mimeType) {
      notes_.push_back("base colour texture '" + reference + "' of material '" +
                       source.GetName().C_Str() +
                       "' is not an embedded or neighbouring PNG or JPEG file; left out");
      return std::nullopt;
    }
    if (const auto it = images_.find(reference); it != images_.end()) {
      return it->second;
    }
    tg::Image image;
    image.name = fs::path(reference).filename().string();
    image.mimeType = *mimeType;
    image.image = std::move(bytes);
    image.as_is = true; // the writer embeds these bytes unchanged
    model_.images.push_back(std::move(image));
    tg::Texture texture;
    texture.source = static_cast<int>(model_.images.size()) - 1;
    model_.textures.push_back(texture);
    const int index = static_cast<int>(model_.textures.size()) - 1;
    images_[reference] = index;
    return index;
  }

  // The texture file inside the input's folder: the reference as a relative path, else its file
  // name (FBX files often hold the author's absolute paths). Never a file outside the folder.
  std::optional<fs::path> textureFile(const std::string& reference) const {
    std::string normalized = reference;
    std::replace(normalized.begin(), normalized.end(), '\\', '/');
    const fs::path asGiven(normalized);
    std::error_code error;
    const fs::path base = fs::weakly_canonical(folder_.empty() ? "." : folder_, error);
    for (const fs::path& candidate :
         {asGiven.is_relative() ? base / asGiven : fs::path(), base / asGiven.filename()}) {
      if (candidate.empty()) {
        continue;
      }
      const fs::path resolved = fs::weakly_canonical(candidate, error);
      const auto [end, _] = std::mismatch(base.begin(), base.end(), resolved.begin());
      if (!error && end == base.end() && fs::is_regular_file(resolved, error)) {
        return resolved;
      }
    }
    return std::nullopt;
  }

  const aiScene& scene_;
  const AssimpJoints& joints_;
  fs::path folder_;
  tg::Model model_;
  GltfBuffer buffer_;
  std::map<std::pair<unsigned, bool>, int> materials_; // (Assimp material, textured) -> glTF
  std::map<std::string, int> images_;
  std::vector<std::string> notes_;
};

} // namespace

Result<FbxDocument> buildFbxDocument(const aiScene& scene, const AssimpJoints& joints,
                                     const fs::path& input) {
  return DocumentBuilder(scene, joints, input).build();
}

} // namespace emotionize
