#pragma once
// The character's own axes and height from a mapped pose, and the check that the pose is a
// standing humanoid at all.
//
// Space: model space of the RigView's pose. Axes are unit vectors, right-handed and
// orthonormal with right = cross(forward, up) (a glTF character facing +Z has its right at -X).
// - up: from the midpoint of the feet to the head;
// - forward: the feet's direction towards the toes (or the feet's end sites) plus the knees'
//   bend (knees point forward), perpendicular to up; when neither says anything, +Z made
//   perpendicular to up (BodyAxes::forward_guessed).
// Both use left and right alike, so the sides a mapper chose can be judged against them.
// Height: top of the head's subtree (its end site when there is one) to the lowest point of the
// feet and toes' subtrees, along up, in model units (metres). When nothing lies above the head
// joint (an end site at the head joint, a leaf head), the crown is estimated from the head
// joint's height above the floor (the head joint at 90% of the stature).

#include <optional>
#include <string>

#include "mapping/humanoid_mapping.hpp"
#include "mapping/rig_view.hpp"

namespace emotionize {

struct BodyAxes {
  glm::vec3 up{0.0F, 1.0F, 0.0F};
  glm::vec3 forward{0.0F, 0.0F, 1.0F};
  glm::vec3 right{-1.0F, 0.0F, 0.0F};
  bool forward_guessed = false;
};

// Needs head and both feet; nothing when they are missing or coincide.
[[nodiscard]] std::optional<BodyAxes> bodyAxes(const RigView& rig, const RoleAssignments& roles);

// Why this pose is not a standing humanoid, or nothing when it is: the spine (hips -> head)
// must lie within 60 degrees of the legs' direction (soles -> upper legs, the sole being the
// toes or else the foot), and a hand must rise above the soles by 15% of the leg length (a
// quadruped's "arms" reach the ground). Needs every required role.
[[nodiscard]] std::optional<std::string> humanoidShapeProblem(const RigView& rig,
                                                              const RoleAssignments& roles);

[[nodiscard]] CharacterFrame measureFrame(const RigView& rig, const RoleAssignments& roles,
                                          const BodyAxes& axes);

} // namespace emotionize
