#include "modify/chain_ik.hpp"

#include <algorithm>
#include <vector>

#include "core/pose.hpp"

namespace emotionize {
namespace {

bool descendsFrom(const Skeleton& skeleton, int joint, int ancestor) {
  for (int j = skeleton.parents[joint]; j >= 0; j = skeleton.parents[j]) {
    if (j == ancestor) {
      return true;
    }
  }
  return false;
}

glm::quat parentRotation(const Skeleton& skeleton, const std::vector<Transform>& model, int joint) {
  const int parent = skeleton.parents[joint];
  return parent < 0 ? glm::quat(1.0F, 0.0F, 0.0F, 0.0F) : model[parent].rotation;
}

glm::quat blend(const glm::quat& from, const glm::quat& to, float weight) {
  return glm::normalize(glm::slerp(from, alignHemisphere(to, from), weight));
}

} // namespace

bool isChain(const Skeleton& skeleton, const IkChain& chain) {
  const auto valid = [&](int j) { return j >= 0 && j < skeleton.size(); };
  return valid(chain.upper) && valid(chain.lower) && valid(chain.end) &&
         descendsFrom(skeleton, chain.lower, chain.upper) &&
         descendsFrom(skeleton, chain.end, chain.lower);
}

TwoBoneIkResult reachWithChain(const Skeleton& skeleton, std::span<Transform> local,
                               const IkChain& chain, const ChainGoal& goal) {
  const float weight = std::clamp(goal.weight, 0.0F, 1.0F);
  std::vector<Transform> model;
  ancestorsToModel(skeleton, local, chain.end, model); // every joint read is one of them
  const int upperParent = skeleton.parents[chain.upper];
  const glm::vec3 upper = model[chain.upper].translation;
  const glm::vec3 lower = model[chain.lower].translation;
  const glm::vec3 end = model[chain.end].translation;
  std::optional<glm::vec3> poleDirection = goal.pole_direction;
  if (!poleDirection && goal.hinge && glm::length(end - upper) > 0.0F) {
    poleDirection = hingeBendDirection(glm::normalize(end - upper),
                                       hingeAxisModel(*goal.hinge, model[chain.lower].rotation));
  }
  // A pole a chain's length out along the direction is clear of the upper->target line.
  const float reach = glm::length(lower - upper) + glm::length(end - lower);
  const TwoBoneIkInput input{upperParent < 0 ? Transform{} : model[upperParent],
                             model[chain.upper],
                             model[skeleton.parents[chain.lower]],
                             model[chain.lower],
                             model[chain.end],
                             goal.position,
                             poleDirection ? upper + reach * *poleDirection : lower,
                             goal.hinge};
  const TwoBoneIkResult solved = solveTwoBoneIk(input);

  local[chain.upper].rotation = blend(local[chain.upper].rotation, solved.upper_local, weight);
  local[chain.lower].rotation = blend(local[chain.lower].rotation, solved.lower_local, weight);
  if (goal.end_rotation) {
    ancestorsToModel(skeleton, local, chain.end, model); // every joint read is one of them
    const glm::quat endLocal = glm::normalize(
        glm::inverse(parentRotation(skeleton, model, chain.end)) * *goal.end_rotation);
    local[chain.end].rotation = blend(local[chain.end].rotation, endLocal, weight);
  }
  return solved;
}

} // namespace emotionize
