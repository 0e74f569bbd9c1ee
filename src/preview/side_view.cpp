#include "preview/side_view.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

#include "core/pose.hpp"

namespace emotionize {
namespace {

// Each drawn role and the role it hangs from; a missing parent role is skipped over to the
// next one up the chain.
constexpr std::array<std::pair<Role, Role>, 21> kRoleParents = {{
    {Role::spine, Role::hips},
    {Role::chest, Role::spine},
    {Role::upperChest, Role::chest},
    {Role::neck, Role::upperChest},
    {Role::head, Role::neck},
    {Role::leftShoulder, Role::upperChest},
    {Role::leftUpperArm, Role::leftShoulder},
    {Role::leftLowerArm, Role::leftUpperArm},
    {Role::leftHand, Role::leftLowerArm},
    {Role::rightShoulder, Role::upperChest},
    {Role::rightUpperArm, Role::rightShoulder},
    {Role::rightLowerArm, Role::rightUpperArm},
    {Role::rightHand, Role::rightLowerArm},
    {Role::leftUpperLeg, Role::hips},
    {Role::leftLowerLeg, Role::leftUpperLeg},
    {Role::leftFoot, Role::leftLowerLeg},
    {Role::leftToes, Role::leftFoot},
    {Role::rightUpperLeg, Role::hips},
    {Role::rightLowerLeg, Role::rightUpperLeg},
    {Role::rightFoot, Role::rightLowerLeg},
    {Role::rightToes, Role::rightFoot},
}};

std::optional<Role> parentRole(Role role) {
  for (const auto& [child, parent] : kRoleParents) {
    if (child == role) {
      return parent;
    }
  }
  return std::nullopt;
}

// The nearest mapped role above `role`, if any.
std::optional<Role> mappedParent(const HumanoidMapping& mapping, Role role) {
  for (std::optional<Role> up = parentRole(role); up; up = parentRole(*up)) {
    if (mapping.has(*up)) {
      return up;
    }
  }
  return std::nullopt;
}

glm::vec2 project(const CharacterFrame& frame, const glm::vec3& p) {
  return {glm::dot(p, frame.forward), glm::dot(p, frame.up)};
}

} // namespace

SideViewPose sideViewPose(const Clip& clip, const HumanoidMapping& mapping, double frame) {
  std::vector<Transform> local;
  sampleLocalPose(clip, frame, local);
  std::vector<Transform> model;
  localToModel(clip.skeleton, local, model);
  const auto at = [&](Role role) { return model[mapping.joint(role)].translation; };

  SideViewPose pose;
  for (const auto& [child, ignored] : kRoleParents) {
    const std::optional<Role> parent = mappedParent(mapping, child);
    if (!mapping.has(child) || !parent) {
      continue;
    }
    const glm::vec3 a = at(*parent);
    const glm::vec3 b = at(child);
    pose.bones.push_back({project(mapping.frame, a), project(mapping.frame, b),
                          roleInfo(child).side,
                          static_cast<double>(glm::dot((a + b) * 0.5F, mapping.frame.right))});
  }
  // The viewer stands on the character's left (forward points right in the picture), so bones
  // further to the character's right are further away.
  std::stable_sort(pose.bones.begin(), pose.bones.end(),
                   [](const SideViewBone& x, const SideViewBone& y) { return x.depth > y.depth; });
  if (mapping.has(Role::hips)) {
    pose.hips = project(mapping.frame, at(Role::hips));
  }
  if (const std::optional<Role> below = mappedParent(mapping, Role::head);
      mapping.has(Role::head) && below) {
    const glm::vec3 head = at(Role::head);
    const glm::vec3 along = head - at(*below);
    const float length = glm::length(along);
    pose.head_centre =
        project(mapping.frame, length > 1e-6F ? head + along * (0.1F / length) : head);
  }
  if (mapping.has(Role::leftFoot)) {
    pose.left_foot = project(mapping.frame, at(Role::leftFoot));
  }
  if (mapping.has(Role::rightFoot)) {
    pose.right_foot = project(mapping.frame, at(Role::rightFoot));
  }
  return pose;
}

float floorHeight(const Clip& clip, const HumanoidMapping& mapping) {
  std::vector<int> joints;
  for (const Role role : {Role::leftFoot, Role::rightFoot, Role::leftToes, Role::rightToes}) {
    if (mapping.has(role)) {
      joints.push_back(mapping.joint(role));
    }
  }
  if (joints.empty()) {
    return 0.0F;
  }
  float lowest = std::numeric_limits<float>::max();
  std::vector<Transform> model;
  for (int k = 0; k < clip.frameCount(); ++k) {
    localToModel(clip.skeleton, framePose(clip, k), model);
    for (const int joint : joints) {
      lowest = std::min(lowest, glm::dot(model[joint].translation, mapping.frame.up));
    }
  }
  return lowest;
}

} // namespace emotionize
