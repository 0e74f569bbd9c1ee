#pragma once
// The roles of one limb in chain order, so mappers can treat arms and legs alike:
// arm = shoulder, upperArm, lowerArm, hand; leg = upperLeg, lowerLeg, foot, toes.
// The first (shoulder) and last (toes) are optional for the limb to count as found.

#include <array>

#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

enum class Limb { leftArm, rightArm, leftLeg, rightLeg };
inline constexpr std::array<Limb, 4> kLimbs{Limb::leftArm, Limb::rightArm, Limb::leftLeg,
                                            Limb::rightLeg};

// Four roles per limb; for arms index 0 is the shoulder, for legs index 3 the toes.
[[nodiscard]] std::array<Role, 4> limbRoles(Limb limb);
[[nodiscard]] bool isArm(Limb limb);
// The three roles the limb needs: upper, lower, end (hand or foot).
[[nodiscard]] std::array<Role, 3> requiredLimbRoles(Limb limb);
// True when the limb's upper, lower and end roles are all assigned.
[[nodiscard]] bool limbComplete(const RoleAssignments& roles, Limb limb);

} // namespace emotionize
