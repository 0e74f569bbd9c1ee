#pragma once
// Two-bone IK applied to one frame of a clip: moves the end of a joint chain (thigh-shin-foot,
// upper arm-forearm-hand) towards a model-space target, blended with the current pose by a
// weight, with the knee or elbow on the side of a pole (by default the current lower joint:
// its current bending plane) and, given the rig's hinge, folding about that axis within its
// range (modify/two_bone_ik.hpp). Only the chain's upper and lower (and, with an end rotation,
// end) local rotations change; every other joint keeps its local transform.

#include <optional>
#include <span>

#include "core/skeleton.hpp"
#include "modify/two_bone_ik.hpp"

namespace emotionize {

struct IkChain {
  int upper = -1;
  int lower = -1;
  int end = -1;
};

// True when the three joints exist and each is a descendant of the previous one.
[[nodiscard]] bool isChain(const Skeleton& skeleton, const IkChain& chain);

struct ChainGoal {
  glm::vec3 position{0.0F};
  std::optional<glm::quat> end_rotation; // model space; absent: the end keeps its local rotation
  float weight = 1.0F;                   // 0 = current pose, 1 = fully on the goal
  // Model space: the side the lower joint is to lie on, seen from the upper joint. Absent: the
  // chain's current bend direction with `hinge`, else the current lower joint.
  std::optional<glm::vec3> pole_direction;
  std::optional<HingeAxis> hinge; // the lower joint's axis (modify/hinge.hpp); absent: from the
                                  // positions
};

// local: the frame's local pose (Clip::frames slice), updated in place. Returns the full-weight
// solve (its reach error says whether the target was reachable).
TwoBoneIkResult reachWithChain(const Skeleton& skeleton, std::span<Transform> local,
                               const IkChain& chain, const ChainGoal& goal);

} // namespace emotionize
