#include "pipeline/body_proportions.hpp"

#include <vector>

#include "core/pose.hpp"

namespace emotionize {
namespace {

constexpr float kHeadLength = 0.13F; // of the height
constexpr float kHeadRadius = 0.06F; // of the height
constexpr float kHandLength = 0.75F; // of the forearm
constexpr float kHandRadius = 0.25F; // of the hand's length
constexpr float kToesLength = 0.4F;  // of the foot
constexpr float kToesRadius = 0.6F;  // of the toes' length

} // namespace

BodyProportions bodyProportions(const Skeleton& skeleton, const HumanoidMapping& mapping) {
  std::vector<Transform> model;
  localToModel(skeleton, skeleton.rest, model);
  const auto distance = [&](Role a, Role b) {
    return glm::distance(model[mapping.joint(a)].translation, model[mapping.joint(b)].translation);
  };
  BodyProportions body;
  body.height_m = mapping.frame.height_m;
  const float height = body.height_m;
  if (mapping.has(Role::head)) {
    body.tips.push_back({mapping.joint(Role::head), kHeadLength * height, kHeadRadius * height});
  }
  for (const auto& [lower, hand] : {std::pair{Role::leftLowerArm, Role::leftHand},
                                    std::pair{Role::rightLowerArm, Role::rightHand}}) {
    if (mapping.has(lower) && mapping.has(hand)) {
      const float length = kHandLength * distance(lower, hand);
      body.tips.push_back({mapping.joint(hand), length, kHandRadius * length});
    }
  }
  for (const auto& [foot, toes] :
       {std::pair{Role::leftFoot, Role::leftToes}, std::pair{Role::rightFoot, Role::rightToes}}) {
    if (mapping.has(foot) && mapping.has(toes)) {
      const float length = kToesLength * distance(foot, toes);
      body.tips.push_back({mapping.joint(toes), length, kToesRadius * length});
    }
  }
  return body;
}

} // namespace emotionize
