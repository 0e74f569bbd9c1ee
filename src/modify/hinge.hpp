#pragma once
// The geometry of a hinge joint (knee, elbow) whose axis is known from the rig: the axis,
// fixed in the lower joint's frame, and the signed flexion about it. Measured from the source
// clip by modify/hinge_limits.hpp; used by the two-bone IK (modify/two_bone_ik.hpp) to fold
// and orient a chain the same way whether it is bent or straight.
//
// Flexion: the signed angle from the upper bone's direction (upper -> lower joint) to the lower
// bone's (lower -> end), both projected onto the plane perpendicular to the axis. 0 is
// straight, positive the way the joint bends, negative hyperextended. Turning the lower joint
// about the axis changes the flexion by exactly the angle turned.
// Space: positions and axes in model space; angles in radians.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace emotionize {

struct HingeAxis {
  glm::vec3 in_lower{0.0F, 0.0F, 1.0F};      // unit, in the lower joint's frame
  float min_flexion_rad = -glm::pi<float>(); // the range the joint may take
  float max_flexion_rad = glm::pi<float>();
};

// The axis in model space, for the lower joint's model rotation.
[[nodiscard]] inline glm::vec3 hingeAxisModel(const HingeAxis& hinge,
                                              const glm::quat& lower_model) {
  return glm::normalize(lower_model * hinge.in_lower);
}

// Flexion of the chain at model-space positions upper, lower, end about the unit `axis`.
[[nodiscard]] float hingeFlexion(const glm::vec3& upper, const glm::vec3& lower,
                                 const glm::vec3& end, const glm::vec3& axis);

// The distance from the upper joint to the end once the lower joint is folded about the unit
// `axis` to `flexion` (the fold keeps the bones' offsets along the axis): the reach of a chain
// at upper, lower, end. Its largest value is at flexion 0.
[[nodiscard]] float hingeReach(const glm::vec3& upper, const glm::vec3& lower, const glm::vec3& end,
                               const glm::vec3& axis, float flexion);

// The direction the joint points to (the knee's front, the elbow's back) for the line from the
// upper joint to the end and the model-space axis: perpendicular to both, the side the lower
// joint moves to as the chain bends. Defined however straight the chain is; zero only when the
// axis lies along the line.
[[nodiscard]] glm::vec3 hingeBendDirection(const glm::vec3& line, const glm::vec3& axis);

} // namespace emotionize
