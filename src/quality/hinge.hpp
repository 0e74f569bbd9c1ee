#pragma once
// Knees and elbows as hinges, read from joint positions and orientations: the signed flexion
// and the direction the knee (or elbow) points, both relative to the hinge axis the SOURCE
// bends about, so one axis judges source and output alike.
//
// A hinge is three mapped joints: upper (upperLeg / upperArm), lower (lowerLeg / lowerArm, the
// hinge itself) and end (foot / hand). Bone directions u = lower - upper, l = end - lower
// (model space). The hinge axis is held in the lower joint's local frame (fixed for a hinge):
// the mean over the source's frames of cross(u, l) (unit u, l) taken into that frame, so frames
// that bend more weigh more. When the source hardly bends the hinge (mean below sin 5 deg) it is
// the anatomical axis at the first frame: a knee bends the shin back (axis -right), an elbow the
// forearm forward (+right), in the character frame.

#include <optional>
#include <vector>

#include "mapping/humanoid_mapping.hpp"
#include "quality/model_frames.hpp"

namespace emotionize {

struct Hinge {
  Role role = Role::leftLowerLeg; // the hinge joint's role
  Side side = Side::left;
  int upper = -1;
  int lower = -1;
  int end = -1;
  glm::vec3 axis_local{1.0F, 0.0F, 0.0F}; // unit, in the lower joint's local frame
};

// The mapped knees and elbows of `mapping` (each needs all three joints), their axes measured
// on `source` (which holds every frame of the source; it must contain the hinges' joints).
[[nodiscard]] std::vector<Hinge> sourceHinges(const HumanoidMapping& mapping,
                                              const ModelFrames& source);

// Degrees: 0 straight, positive bent about the hinge axis the way the source bends it,
// negative bent backwards (past straight).
[[nodiscard]] double signedFlexionDeg(const Hinge& hinge, const ModelFrames& frames, int frame);

// The unit direction the hinge points, perpendicular to the line from upper to end: the hinge
// axis turned with the lower joint, crossed with that line. Nothing when the axis lies within
// 17 deg of the line (a limb folded out of its plane), where the direction is unstable.
[[nodiscard]] std::optional<glm::vec3> hingeDirection(const Hinge& hinge, const ModelFrames& frames,
                                                      int frame);

} // namespace emotionize
