#include "io/body_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/pose.hpp"

namespace emotionize {
namespace {

constexpr float kMinBoneLength_m = 0.01F;
constexpr float kMaxOffsetChange_m = 0.01F;
constexpr int kSides = 6;
// Where along the bone the capsule reaches its full radius, from either end.
constexpr float kShoulder = 0.15F;

// Two unit vectors perpendicular to `axis` and to each other, with cross(u, v) == axis.
void perpendicularBasis(const glm::vec3& axis, glm::vec3& u, glm::vec3& v) {
  const glm::vec3 a = std::abs(axis.x) < 0.9F ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  u = glm::normalize(glm::cross(a, axis));
  v = glm::cross(axis, u);
}

float boneRadius(float length) {
  return std::clamp(0.12F * length, 0.005F, 0.05F);
}

void addCapsule(BodyMesh& mesh, const glm::vec3& head, const glm::vec3& tail, float radius,
                std::uint16_t joint) {
  const glm::vec3 bone = tail - head;
  const float length = glm::length(bone);
  const glm::vec3 axis = bone / length;
  glm::vec3 u;
  glm::vec3 v;
  perpendicularBasis(axis, u, v);

  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  auto addVertex = [&](const glm::vec3& position, const glm::vec3& normal) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(glm::normalize(normal));
    mesh.joints.push_back(joint);
  };
  addVertex(head, -axis);
  addVertex(tail, axis);
  // Two rings of kSides vertices: ring 0 near the head, ring 1 near the tail.
  for (int ring = 0; ring < 2; ++ring) {
    const float along = ring == 0 ? kShoulder : 1.0F - kShoulder;
    const glm::vec3 centre = head + bone * along;
    for (int side = 0; side < kSides; ++side) {
      const float angle = 2.0F * std::numbers::pi_v<float> * static_cast<float>(side) / kSides;
      const glm::vec3 radial = std::cos(angle) * u + std::sin(angle) * v;
      addVertex(centre + radius * radial, radial);
    }
  }
  auto ringVertex = [&](int ring, int side) {
    return base + 2U + static_cast<std::uint32_t>(ring * kSides + side % kSides);
  };
  for (int side = 0; side < kSides; ++side) {
    // Head cap, seen from -axis; tail cap, seen from +axis; then the side quad.
    mesh.indices.insert(mesh.indices.end(), {base, ringVertex(0, side + 1), ringVertex(0, side)});
    mesh.indices.insert(mesh.indices.end(),
                        {base + 1U, ringVertex(1, side), ringVertex(1, side + 1)});
    const std::uint32_t a = ringVertex(0, side);
    const std::uint32_t b = ringVertex(0, side + 1);
    const std::uint32_t c = ringVertex(1, side + 1);
    const std::uint32_t d = ringVertex(1, side);
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
  }
}

bool keepsItsOffset(const Skeleton& skeleton, std::span<const Clip> clips, int joint) {
  for (const Clip& clip : clips) {
    for (int k = 0; k < clip.frameCount(); ++k) {
      const glm::vec3 offset = clip.local(k, joint).translation;
      if (glm::length(offset - skeleton.rest[joint].translation) > kMaxOffsetChange_m) {
        return false;
      }
    }
  }
  return true;
}

} // namespace

BodyMesh buildBodyMesh(const Skeleton& skeleton, std::span<const Clip> clips,
                       const BodyProportions& proportions, const std::vector<bool>& keptOffsets) {
  std::vector<Transform> model;
  localToModel(skeleton, skeleton.rest, model);
  const float height =
      proportions.height_m > 0.0F ? proportions.height_m : restPoseExtent(skeleton);
  const float minLength = kMinCapsuleFraction * height;
  BodyMesh mesh;
  std::vector<bool> carriesBone(skeleton.size(), false);
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    const int parent = skeleton.parents[joint];
    if (parent < 0) {
      continue;
    }
    const glm::vec3 head = model[parent].translation;
    const glm::vec3 tail = model[joint].translation;
    const float length = glm::length(tail - head);
    const bool known = static_cast<size_t>(joint) < keptOffsets.size() && keptOffsets[joint];
    if (length > kMinBoneLength_m && (known || keepsItsOffset(skeleton, clips, joint))) {
      const float drawn = std::max(length, minLength);
      addCapsule(mesh, head, head + (tail - head) * (drawn / length), boneRadius(drawn),
                 static_cast<std::uint16_t>(parent));
      carriesBone[parent] = true;
    }
  }
  // A joint all of whose children sit on it (CMU's hips, whose hip and back joints start at
  // the hips) gets a part towards its nearest descendant that lies away from it, through links
  // that keep their offsets.
  std::vector<std::vector<int>> children(skeleton.size());
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    if (skeleton.parents[joint] >= 0) {
      children[skeleton.parents[joint]].push_back(joint);
    }
  }
  const auto rigid = [&](int joint) {
    return (static_cast<size_t>(joint) < keptOffsets.size() && keptOffsets[joint]) ||
           keepsItsOffset(skeleton, clips, joint);
  };
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    if (carriesBone[joint]) {
      continue;
    }
    const glm::vec3 base = model[joint].translation;
    std::vector<int> open = children[joint];
    for (size_t next = 0; next < open.size(); ++next) {
      const int descendant = open[next];
      if (!rigid(descendant)) {
        continue;
      }
      const glm::vec3 away = model[descendant].translation - base;
      const float length = glm::length(away);
      if (length > kMinBoneLength_m) {
        const float drawn = std::max(length, minLength);
        addCapsule(mesh, base, base + away * (drawn / length), boneRadius(drawn),
                   static_cast<std::uint16_t>(joint));
        carriesBone[joint] = true;
        break;
      }
      open.insert(open.end(), children[descendant].begin(), children[descendant].end());
    }
  }
  for (const BodyTip& tip : proportions.tips) {
    if (tip.joint < 0 || tip.joint >= skeleton.size() || carriesBone[tip.joint]) {
      continue;
    }
    const int parent = skeleton.parents[tip.joint];
    const glm::vec3 base = model[tip.joint].translation;
    const glm::vec3 along = parent < 0 ? glm::vec3(0.0F) : base - model[parent].translation;
    if (glm::length(along) <= kMinBoneLength_m) {
      continue; // no direction to grow in
    }
    const float length = std::max(tip.length_m, minLength);
    addCapsule(mesh, base, base + glm::normalize(along) * length, tip.radius_m,
               static_cast<std::uint16_t>(tip.joint));
  }
  return mesh;
}

} // namespace emotionize
