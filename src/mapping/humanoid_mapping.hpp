#pragma once
// Which joint of a clip plays each humanoid role, how it was found, and the character frame.
// Mapping annotates, it does not retarget: outputs keep the source rig.

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mapping/humanoid_role.hpp"

namespace emotionize {

enum class MatchSource { none, name, structure, user };

struct RoleAssignment {
  int joint = -1; // index into the clip's skeleton, -1 when the role is absent
  MatchSource source = MatchSource::none;
};

// One assignment per role, in Role order.
using RoleAssignments = std::array<RoleAssignment, kRoleCount>;

// The character's own axes in model space (unit, orthonormal, right-handed:
// right = cross(forward, up)), from the mapped rest pose or first frame, and its height.
struct CharacterFrame {
  glm::vec3 up{0.0F, 1.0F, 0.0F};
  glm::vec3 forward{0.0F, 0.0F, 1.0F};
  glm::vec3 right{-1.0F, 0.0F, 0.0F};
  float height_m = 1.7F;        // floor to top of head
  bool forward_guessed = false; // the pose did not show the facing; forward is +Z made level
};

struct HumanoidMapping {
  RoleAssignments roles{};
  CharacterFrame frame;
  std::vector<std::string> warnings; // e.g. a "left" arm found on the right side

  [[nodiscard]] int joint(Role role) const { return roles[static_cast<int>(role)].joint; }
  [[nodiscard]] bool has(Role role) const { return joint(role) >= 0; }
};

} // namespace emotionize
