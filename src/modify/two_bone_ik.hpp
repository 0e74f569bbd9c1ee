#pragma once
// Analytic two-bone IK (thigh-shin-foot, upper arm-forearm-hand).
//
// Space: every input transform is a model-space transform (core/pose.hpp: relative to the
// clip's origin, metres, +Y up) of the current pose; the target and the pole are model-space
// points. The chain is upper -> lower -> end; `parent` is the model transform of upper's
// parent (identity for a root) and `lower_parent` the model transform of lower's parent in
// the current pose (equal to `upper` when lower is upper's child; with a twist joint in
// between it is that joint).
//
// The lower joint turns about its hinge axis so the chain gets the right length, then the upper
// joint swings the end onto the target and twists about the upper->target line so the lower
// joint (knee, elbow) lies on the pole's side: the bend plane contains the pole.
//
// With `hinge` (the axis known from the rig, modify/hinge.hpp; ozz-animation's IKTwoBoneJob
// works the same way) the fold turns about that axis to a flexion within its range, and the
// twist puts the chain's bend direction (modify/hinge.hpp hingeBendDirection) towards the pole:
// both are defined however straight the chain is, so a nearly straight leg whose target moves a
// little turns a little. Pass a pole well off the upper->target line (e.g. the source's bend
// direction times a bone length); the knee point itself says little about the side when the
// leg is nearly straight.
// Without `hinge` the axis is the normal of the plane upper, lower, end (undefined for a
// straight chain: then the plane through the pole); a pole within 0.2 x the shorter bone of the
// upper->target line then twists the chain only partly (none at all on the line).
// An unreachable target gets the chain straightened towards it (the closest point along the
// line upper->target, as straight as the hinge's range allows). Straight chains, a pole on the
// upper->target line, a target on the upper joint and zero-length bones are handled without NaN
// (a zero-length bone leaves the other bone to aim alone; two zero-length bones change nothing).

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>

#include "core/transform.hpp"
#include "modify/hinge.hpp"

namespace emotionize {

struct TwoBoneIkInput {
  Transform parent;
  Transform upper;
  Transform lower_parent;
  Transform lower;
  Transform end;
  glm::vec3 target{0.0F};
  glm::vec3 pole{0.0F};
  std::optional<HingeAxis> hinge; // absent: the axis from the three positions
};

struct TwoBoneIkResult {
  glm::quat upper_local{1.0F, 0.0F, 0.0F, 0.0F}; // relative to `parent`
  glm::quat lower_local{1.0F, 0.0F, 0.0F, 0.0F}; // relative to `lower_parent` after the solve
  glm::quat upper_model{1.0F, 0.0F, 0.0F, 0.0F};
  glm::quat lower_model{1.0F, 0.0F, 0.0F, 0.0F};
  glm::vec3 end_position{0.0F}; // where the end lands, model space
  float reach_error_m = 0.0F;   // |end_position - target|
  bool reached = false;         // reach_error_m <= kTwoBoneIkTolerance_m
};

inline constexpr float kTwoBoneIkTolerance_m = 1e-4F;

[[nodiscard]] TwoBoneIkResult solveTwoBoneIk(const TwoBoneIkInput& input);

// The shortest-arc rotation taking direction `from` onto direction `to` (any lengths); identity
// when either is zero; a half turn about a perpendicular axis when they are opposite.
[[nodiscard]] glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to);

} // namespace emotionize
