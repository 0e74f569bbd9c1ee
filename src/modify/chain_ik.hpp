#pragma once
// Two-bone IK applied to one frame of a clip: moves the end of a joint chain (thigh-shin-foot,
// upper arm-forearm-hand) towards a model-space target, blended with the current pose by a
// weight, with the knee or elbow kept in its current bending plane (the current lower joint is
// the pole). Only the chain's upper and lower (and, with an end rotation, end) local rotations
// change; every other joint keeps its local transform.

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
};

// local: the frame's local pose (Clip::frames slice), updated in place. Returns the full-weight
// solve (its reach error says whether the target was reachable).
TwoBoneIkResult reachWithChain(const Skeleton& skeleton, std::span<Transform> local,
                               const IkChain& chain, const ChainGoal& goal);

} // namespace emotionize
