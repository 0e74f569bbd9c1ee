#include "io/assimp_scene.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <string_view>

#include <assimp/metadata.h>

namespace emotionize {
namespace {

constexpr float kUniformScaleTolerance = 1e-4F; // relative

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

bool isHelper(const aiNode* node) {
  return std::string_view(node->mName.C_Str()).find("$AssimpFbx$") != std::string_view::npos;
}

bool carriesOnlySkinnedMeshes(const aiScene& scene, const aiNode* node) {
  if (node->mNumMeshes == 0) {
    return false;
  }
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    if (scene.mMeshes[node->mMeshes[i]]->mNumBones == 0) {
      return false;
    }
  }
  return true;
}

// A number from the scene's metadata, whatever type the importer stored it as.
double metadataNumber(const aiScene& scene, const char* key, double fallback) {
  if (scene.mMetaData == nullptr) {
    return fallback;
  }
  int32_t i = 0;
  float f = 0.0F;
  double d = 0.0;
  uint64_t u = 0;
  if (scene.mMetaData->Get(key, i)) {
    return i;
  }
  if (scene.mMetaData->Get(key, d)) {
    return d;
  }
  if (scene.mMetaData->Get(key, f)) {
    return f;
  }
  if (scene.mMetaData->Get(key, u)) {
    return static_cast<double>(u);
  }
  return fallback;
}

struct GlobalSettings {
  glm::mat4 matrix{1.0F}; // file axes and units -> metres, +Y up
  std::string note;
};

std::string axisName(int axis, int sign) {
  return std::string(sign < 0 ? "-" : "+") + static_cast<char>('X' + axis);
}

// FBX's axis system: the up axis becomes +Y, the front axis +Z, the coordinate axis +X;
// UnitScaleFactor is centimetres per unit.
Result<GlobalSettings> fbxGlobalSettings(const aiScene& scene, const std::string& file) {
  const int up = static_cast<int>(metadataNumber(scene, "UpAxis", 1));
  const int upSign = metadataNumber(scene, "UpAxisSign", 1) < 0 ? -1 : 1;
  const int front = static_cast<int>(metadataNumber(scene, "FrontAxis", 2));
  const int frontSign = metadataNumber(scene, "FrontAxisSign", 1) < 0 ? -1 : 1;
  const int coord = static_cast<int>(metadataNumber(scene, "CoordAxis", 0));
  const int coordSign = metadataNumber(scene, "CoordAxisSign", 1) < 0 ? -1 : 1;
  const double unit = metadataNumber(scene, "UnitScaleFactor", 1.0);
  const std::set<int> axes{up, front, coord};
  if (axes.size() != 3 || *axes.begin() != 0 || *axes.rbegin() != 2) {
    return Error{file, "GlobalSettings: UpAxis " + std::to_string(up) + ", FrontAxis " +
                           std::to_string(front) + " and CoordAxis " + std::to_string(coord) +
                           " are not three different axes 0, 1, 2"};
  }
  if (!(unit > 0.0) || !std::isfinite(unit)) {
    return Error{file, "GlobalSettings: UnitScaleFactor " + number(unit) + " is not positive"};
  }
  GlobalSettings settings;
  glm::mat4 axesToOutput(0.0F); // row r of the rotation picks the file axis that becomes axis r
  axesToOutput[coord][0] = static_cast<float>(coordSign);
  axesToOutput[up][1] = static_cast<float>(upSign);
  axesToOutput[front][2] = static_cast<float>(frontSign);
  axesToOutput[3][3] = 1.0F;
  const auto metres = static_cast<float>(unit / 100.0);
  settings.matrix = axesToOutput * glm::mat4(glm::mat3(metres));
  settings.note = "FBX GlobalSettings: UnitScaleFactor " + number(unit) +
                  " (1 unit = " + number(unit) + " cm), scaled by " + number(metres) +
                  " to metres; up axis " + axisName(up, upSign) + ", front " +
                  axisName(front, frontSign) + ", coord " + axisName(coord, coordSign) +
                  " turned to +Y up, +Z front, +X";
  return settings;
}

class JointBuilder {
public:
  JointBuilder(const aiScene& scene, AssimpJoints& out) : scene_(scene), out_(out) {}

  void visit(const aiNode* node, int parent, std::vector<const aiNode*> pending) {
    if (isHelper(node)) {
      if (node->mNumChildren == 0) {
        if (carriesOnlySkinnedMeshes(scene_, node)) {
          out_.mesh_holders.push_back(node);
        } else if (parent >= 0) {
          out_.node_joint[node] = parent; // a geometry offset: its meshes ride on the joint
        }
        return;
      }
      pending.push_back(node);
      for (unsigned c = 0; c < node->mNumChildren; ++c) {
        visit(node->mChildren[c], parent, pending);
      }
      return;
    }
    if (node->mNumChildren == 0 && carriesOnlySkinnedMeshes(scene_, node)) {
      out_.mesh_holders.push_back(node);
      return;
    }
    pending.push_back(node);
    Transform local;
    for (const aiNode* part : pending) {
      local = local * transformFromMatrix(toGlm(part->mTransformation));
    }
    std::string name = node->mName.length == 0 ? "node" + std::to_string(out_.skeleton.size())
                                               : std::string(node->mName.C_Str());
    while (taken_.count(name) != 0) {
      name += "#" + std::to_string(out_.skeleton.size());
    }
    taken_.insert(name);
    const int joint = out_.skeleton.add(name, parent, local);
    for (const aiNode* part : pending) {
      out_.node_joint[part] = joint;
    }
    out_.chains.push_back(std::move(pending));
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      visit(node->mChildren[c], joint, {});
    }
  }

private:
  const aiScene& scene_;
  AssimpJoints& out_;
  std::set<std::string> taken_;
};

const aiNode* meshNode(const aiNode* node, unsigned mesh) {
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    if (node->mMeshes[i] == mesh) {
      return node;
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    if (const aiNode* found = meshNode(node->mChildren[c], mesh)) {
      return found;
    }
  }
  return nullptr;
}

// Rest = the bind pose where a skin gives one (bind world = mesh world * offset^-1), else the
// nodes' own transforms; in file units, relative to the parent joint.
void restFromBindPose(const aiScene& scene, AssimpJoints& joints) {
  const int count = joints.skeleton.size();
  std::vector<bool> bound(static_cast<std::size_t>(count), false);
  std::vector<aiMatrix4x4> world(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) {
    world[j] = belowRoot(joints.chains[j].back());
  }
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    const aiNode* holder = meshNode(scene.mRootNode, m);
    if (holder == nullptr) {
      continue;
    }
    const aiMatrix4x4 meshWorld = belowRoot(holder);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiNode* boneNode = scene.mRootNode->FindNode(mesh->mBones[b]->mName);
      const auto it =
          boneNode == nullptr ? joints.node_joint.end() : joints.node_joint.find(boneNode);
      if (it == joints.node_joint.end() || bound[it->second]) {
        continue;
      }
      aiMatrix4x4 offset = mesh->mBones[b]->mOffsetMatrix;
      world[it->second] = meshWorld * offset.Inverse();
      bound[it->second] = true;
    }
  }
  for (int j = 0; j < count; ++j) {
    if (!bound[j]) {
      continue;
    }
    const int parent = joints.skeleton.parents[j];
    aiMatrix4x4 parentWorld; // identity for a root
    if (parent >= 0) {
      parentWorld = world[parent];
    }
    joints.skeleton.rest[j] = transformFromMatrix(toGlm(parentWorld.Inverse() * world[j]));
  }
}

} // namespace

glm::mat4 toGlm(const aiMatrix4x4& m) {
  glm::mat4 out;
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      out[column][row] = m[static_cast<unsigned>(row)][column];
    }
  }
  return out;
}

aiMatrix4x4 belowRoot(const aiNode* node) {
  aiMatrix4x4 m;
  for (; node != nullptr && node->mParent != nullptr; node = node->mParent) {
    m = node->mTransformation * m;
  }
  return m;
}

Transform toOutputLocal(const AssimpJoints& joints, int joint, Transform local) {
  local.translation *= joints.unit_scale;
  return joints.skeleton.parents[joint] < 0 ? joints.to_output * local : local;
}

Result<AssimpJoints> assimpJoints(const aiScene& scene, bool fbx, const std::string& file) {
  AssimpJoints joints;
  glm::mat4 settings(1.0F);
  if (fbx) {
    Result<GlobalSettings> global = fbxGlobalSettings(scene, file);
    if (!global) {
      return global.error();
    }
    settings = global->matrix;
    joints.conversion_note = global->note;
  }
  const glm::mat4 toOutput = settings * toGlm(scene.mRootNode->mTransformation);
  if (glm::determinant(glm::mat3(toOutput)) <= 0.0F) {
    return Error{file, "the file's axes are left-handed (or degenerate); only right-handed "
                       "axis systems are supported"};
  }
  const Transform decomposed = transformFromMatrix(toOutput);
  const glm::vec3 s = decomposed.scale;
  if (std::abs(s.x - s.y) > kUniformScaleTolerance * s.x ||
      std::abs(s.x - s.z) > kUniformScaleTolerance * s.x) {
    return Error{file, "the file's global transform scales its axes differently (" + number(s.x) +
                           ", " + number(s.y) + ", " + number(s.z) +
                           "); only a uniform unit scale is supported"};
  }
  joints.unit_scale = s.x;
  joints.to_output = {decomposed.translation, decomposed.rotation, glm::vec3(1.0F)};
  if (!fbx) {
    const glm::vec3 up = glm::inverse(decomposed.rotation) * glm::vec3(0.0F, 1.0F, 0.0F);
    joints.conversion_note = "scene root transform (the file's units and up axis as Assimp "
                             "reads them): scaled by " +
                             number(joints.unit_scale) + " to metres, rotated so that (" +
                             number(up.x) + ", " + number(up.y) + ", " + number(up.z) +
                             ") of the file is up";
  }

  JointBuilder builder(scene, joints);
  for (unsigned c = 0; c < scene.mRootNode->mNumChildren; ++c) {
    builder.visit(scene.mRootNode->mChildren[c], -1, {});
  }
  if (joints.skeleton.size() == 0) {
    return Error{file, "no skeleton: the scene has no nodes below its root"};
  }
  restFromBindPose(scene, joints);
  for (int j = 0; j < joints.skeleton.size(); ++j) {
    joints.skeleton.rest[j] = toOutputLocal(joints, j, joints.skeleton.rest[j]);
  }
  return joints;
}

} // namespace emotionize
