#include "mapping/humanoid_role.hpp"

namespace emotionize {

namespace {
using enum Role;
using enum RangeCategory;
constexpr std::array<RoleInfo, kRoleCount> kRoles{{
    {hips, "hips", true, C, Side::center},
    {spine, "spine", true, C, Side::center},
    {chest, "chest", false, C, Side::center},
    {upperChest, "upperChest", false, C, Side::center},
    {neck, "neck", false, C, Side::center},
    {head, "head", true, C, Side::center},
    {leftShoulder, "leftShoulder", false, B, Side::left},
    {leftUpperArm, "leftUpperArm", true, B, Side::left},
    {leftLowerArm, "leftLowerArm", true, A, Side::left},
    {leftHand, "leftHand", true, A, Side::left},
    {rightShoulder, "rightShoulder", false, B, Side::right},
    {rightUpperArm, "rightUpperArm", true, B, Side::right},
    {rightLowerArm, "rightLowerArm", true, A, Side::right},
    {rightHand, "rightHand", true, A, Side::right},
    {leftUpperLeg, "leftUpperLeg", true, B, Side::left},
    {leftLowerLeg, "leftLowerLeg", true, C, Side::left},
    {leftFoot, "leftFoot", true, C, Side::left},
    {leftToes, "leftToes", false, C, Side::left},
    {rightUpperLeg, "rightUpperLeg", true, B, Side::right},
    {rightLowerLeg, "rightLowerLeg", true, C, Side::right},
    {rightFoot, "rightFoot", true, C, Side::right},
    {rightToes, "rightToes", false, C, Side::right},
}};
} // namespace

const std::array<RoleInfo, kRoleCount>& roleTable() {
  return kRoles;
}
const RoleInfo& roleInfo(Role role) {
  return kRoles[static_cast<int>(role)];
}
std::string_view roleName(Role role) {
  return roleInfo(role).name;
}

std::optional<Role> roleFromName(std::string_view name) {
  for (const RoleInfo& info : kRoles) {
    if (info.name == name) {
      return info.role;
    }
  }
  return std::nullopt;
}

std::string_view categoryName(RangeCategory category) {
  switch (category) {
  case A: return "A";
  case B: return "B";
  case C: return "C";
  }
  return "C";
}

Role mirrorRole(Role role) {
  const RoleInfo& info = roleInfo(role);
  if (info.side == Side::center) {
    return role;
  }
  const int offset = static_cast<int>(rightShoulder) - static_cast<int>(leftShoulder);
  const bool isArm = static_cast<int>(role) <= static_cast<int>(rightHand);
  const int legOffset = static_cast<int>(rightUpperLeg) - static_cast<int>(leftUpperLeg);
  const int step = isArm ? offset : legOffset;
  return static_cast<Role>(static_cast<int>(role) + (info.side == Side::left ? step : -step));
}

} // namespace emotionize
