#pragma once
// The humanoid reference skeleton: roles after the VRM humanoid bone set, and the thesis's
// range categories (A: forearms and hands, B: shoulders, upper arms, thighs, C: the rest).
// Left and right are the character's own sides.

#include <array>
#include <optional>
#include <string_view>

namespace emotionize {

enum class Role : int {
  hips,
  spine,
  chest,
  upperChest,
  neck,
  head,
  leftShoulder,
  leftUpperArm,
  leftLowerArm,
  leftHand,
  rightShoulder,
  rightUpperArm,
  rightLowerArm,
  rightHand,
  leftUpperLeg,
  leftLowerLeg,
  leftFoot,
  leftToes,
  rightUpperLeg,
  rightLowerLeg,
  rightFoot,
  rightToes,
};
inline constexpr int kRoleCount = 22;

enum class RangeCategory { A, B, C };
enum class Side { center, left, right };

struct RoleInfo {
  Role role;
  std::string_view name; // VRM name: "leftUpperArm"
  bool required;
  RangeCategory category;
  Side side;
};

// One row per role, in Role order: the data that profiles and the mapper refer to.
[[nodiscard]] const std::array<RoleInfo, kRoleCount>& roleTable();
[[nodiscard]] const RoleInfo& roleInfo(Role role);
[[nodiscard]] std::string_view roleName(Role role);
[[nodiscard]] std::optional<Role> roleFromName(std::string_view name);
[[nodiscard]] std::string_view categoryName(RangeCategory category); // "A", "B", "C"
// The same role on the other side (leftHand <-> rightHand); center roles map to themselves.
[[nodiscard]] Role mirrorRole(Role role);

} // namespace emotionize
