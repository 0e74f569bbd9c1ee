#include "mapping/limb_roles.hpp"

namespace emotionize {

std::array<Role, 4> limbRoles(Limb limb) {
  using enum Role;
  switch (limb) {
  case Limb::leftArm: return {leftShoulder, leftUpperArm, leftLowerArm, leftHand};
  case Limb::rightArm: return {rightShoulder, rightUpperArm, rightLowerArm, rightHand};
  case Limb::leftLeg: return {leftUpperLeg, leftLowerLeg, leftFoot, leftToes};
  case Limb::rightLeg: return {rightUpperLeg, rightLowerLeg, rightFoot, rightToes};
  }
  return {leftShoulder, leftUpperArm, leftLowerArm, leftHand};
}

bool isArm(Limb limb) {
  return limb == Limb::leftArm || limb == Limb::rightArm;
}

std::array<Role, 3> requiredLimbRoles(Limb limb) {
  const std::array<Role, 4> roles = limbRoles(limb);
  return isArm(limb) ? std::array<Role, 3>{roles[1], roles[2], roles[3]}
                     : std::array<Role, 3>{roles[0], roles[1], roles[2]};
}

bool limbComplete(const RoleAssignments& roles, Limb limb) {
  for (const Role role : requiredLimbRoles(limb)) {
    if (roles[static_cast<int>(role)].joint < 0) {
      return false;
    }
  }
  return true;
}

} // namespace emotionize
