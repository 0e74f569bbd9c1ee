#pragma once
// The character frame over time, upright: up is the vertical (mapping/vertical_axis.hpp, the
// world axis nearest the character's up), forward HumanoidMapping::frame's forward levelled
// (made perpendicular to the vertical), right = cross(forward, up). When the character turns,
// "forward" and "right" turn with it. Posture offsets and posture measurements use these
// per-frame axes so a bent head stays bent forward on a curved walk, and they read no lean of
// the pose the mapping measured its frame in (a rest pose, or a first frame in mid-stride):
// the same motion from two rigs whose rest poses differ gets the same axes.
//
// Heading: the twist about the vertical of the hips' model rotation relative to frame 0.
// Without a mapped hips joint the axes stay fixed.

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

struct FrameAxes {
  glm::vec3 right{-1.0F, 0.0F, 0.0F};
  glm::vec3 up{0.0F, 1.0F, 0.0F};
  glm::vec3 forward{0.0F, 0.0F, 1.0F};
};

// One entry per frame of `clip`.
[[nodiscard]] std::vector<FrameAxes> characterAxesOverTime(const Clip& clip,
                                                           const HumanoidMapping& mapping);

// The model-space rotation of `joint` at `frame` (its ancestors composed).
[[nodiscard]] glm::quat modelRotation(const Clip& clip, int frame, int joint);

// The part of `q` that rotates about the unit `axis` (swing-twist decomposition).
[[nodiscard]] glm::quat twistAbout(const glm::quat& q, const glm::vec3& axis);

// Pitch (positive forward) and roll (positive to the character's right) of a direction in
// the character frame, degrees.
[[nodiscard]] glm::dvec2 tiltDeg(const glm::vec3& direction, const FrameAxes& axes);

// In the head's local space: the direction the head points along (towards its first child,
// else continuing the bone from its parent in the rest pose).
[[nodiscard]] glm::vec3 headAxisLocal(const Clip& clip, int head);

} // namespace emotionize
