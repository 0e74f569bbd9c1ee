#include "modify/hinge_limits.hpp"

#include <algorithm>
#include <cmath>

#include "core/pose.hpp"

namespace emotionize {
namespace {

struct HingeRoles {
  Role upper, lower, end;
  bool knee;
};
constexpr HingeRoles kHingeRoles[] = {
    {Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot, true},
    {Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot, true},
    {Role::leftUpperArm, Role::leftLowerArm, Role::leftHand, false},
    {Role::rightUpperArm, Role::rightLowerArm, Role::rightHand, false},
};

// A chain whose mean bend normal is shorter than this (the sine of its typical flexion) is
// held too straight for its axis to be known (the quality measure's threshold too).
const float kMinMeanBend = std::sin(glm::radians(5.0F));
// A detached end's leaf lies on average within this fraction of the lower bone from the end.
constexpr float kLeafTolerance = 0.1F;

// For an end joint that is not the lower joint's descendant: the lower joint's descendant
// whose source positions lie nearest the end's on average (the shin's tip under an IK-driven
// foot), or -1 when none comes within kLeafTolerance of the lower bone's length.
int leafAtDetachedEnd(const Clip& source, const IkChain& chain) {
  std::vector<int> candidates;
  for (int j = chain.lower + 1; j < source.skeleton.size(); ++j) {
    if (isChain(source.skeleton, {chain.upper, chain.lower, j})) {
      candidates.push_back(j);
    }
  }
  std::vector<double> distance(candidates.size(), 0.0);
  double boneLength = 0.0;
  std::vector<Transform> model;
  std::vector<Transform> endModel;
  for (int k = 0; k < source.frameCount(); ++k) {
    const std::span<const Transform> pose = framePose(source, k);
    ancestorsToModel(source.skeleton, pose, chain.end, endModel);
    const glm::vec3 end = endModel[chain.end].translation;
    for (size_t i = 0; i < candidates.size(); ++i) {
      ancestorsToModel(source.skeleton, pose, candidates[i], model);
      distance[i] += glm::length(model[candidates[i]].translation - end);
      if (i == 0) {
        boneLength += glm::length(end - model[chain.lower].translation);
      }
    }
  }
  const auto nearest = std::min_element(distance.begin(), distance.end());
  if (nearest == distance.end() || *nearest > kLeafTolerance * boneLength) {
    return -1;
  }
  return candidates[static_cast<size_t>(nearest - distance.begin())];
}

// Soft limit of `x` beyond `start` towards `limit` (below it when `below`, else above):
// unchanged up to `start`, then an exponential approach with slope 1 at `start` that never
// reaches `limit`; a hard clamp when the two coincide.
float approach(float x, float start, float limit, bool below) {
  if (below ? x >= start : x <= start) {
    return x;
  }
  const float band = limit - start; // signed: negative below
  if (band == 0.0F) {
    return limit;
  }
  return limit - band * std::exp(-(x - start) / band);
}

} // namespace

std::vector<HingeLimit> measureHingeLimits(const Clip& source, const HumanoidMapping& mapping) {
  std::vector<HingeLimit> hinges;
  std::vector<Transform> model;
  for (const HingeRoles& roles : kHingeRoles) {
    HingeLimit hinge;
    hinge.role = roles.lower;
    hinge.chain = {mapping.joint(roles.upper), mapping.joint(roles.lower),
                   mapping.joint(roles.end)};
    const auto mapped = [&](int j) { return j >= 0 && j < source.skeleton.size(); };
    if (source.frameCount() == 0 || !mapped(hinge.chain.upper) || !mapped(hinge.chain.lower) ||
        !mapped(hinge.chain.end)) {
      continue;
    }
    if (!isChain(source.skeleton, hinge.chain)) {
      hinge.detached_end = hinge.chain.end;
      hinge.chain.end = leafAtDetachedEnd(source, hinge.chain);
      if (hinge.chain.end < 0) {
        continue;
      }
    }
    const IkChain& c = hinge.chain;
    std::vector<Transform> upper, lower, end; // model transforms per frame
    glm::vec3 sum{0.0F};
    for (int k = 0; k < source.frameCount(); ++k) {
      ancestorsToModel(source.skeleton, framePose(source, k), c.end, model);
      upper.push_back(model[c.upper]);
      lower.push_back(model[c.lower]);
      end.push_back(model[c.end]);
      const glm::vec3 upperBone = model[c.lower].translation - model[c.upper].translation;
      const glm::vec3 lowerBone = model[c.end].translation - model[c.lower].translation;
      if (glm::length(upperBone) > 1e-6F && glm::length(lowerBone) > 1e-6F) {
        sum += glm::inverse(model[c.lower].rotation) *
               glm::cross(glm::normalize(upperBone), glm::normalize(lowerBone));
      }
    }
    if (glm::length(sum) >= kMinMeanBend * static_cast<float>(source.frameCount())) {
      hinge.axis.in_lower = glm::normalize(sum);
    } else {
      const glm::vec3 anatomical = roles.knee ? -mapping.frame.right : mapping.frame.right;
      hinge.axis.in_lower = glm::normalize(glm::inverse(lower.front().rotation) * anatomical);
    }
    hinge.source_min_rad = glm::pi<float>();
    hinge.source_max_rad = -glm::pi<float>();
    for (size_t k = 0; k < upper.size(); ++k) {
      const float flexion =
          hingeFlexion(upper[k].translation, lower[k].translation, end[k].translation,
                       hingeAxisModel(hinge.axis, lower[k].rotation));
      hinge.source_min_rad = std::min(hinge.source_min_rad, flexion);
      hinge.source_max_rad = std::max(hinge.source_max_rad, flexion);
    }
    hinge.axis.min_flexion_rad = std::min(hinge.source_min_rad, 0.0F);
    hinge.axis.max_flexion_rad =
        std::min(std::max(hinge.source_max_rad + kHingeMarginRad, kHingeFoldRad), glm::pi<float>());
    hinges.push_back(hinge);
  }
  return hinges;
}

float limitFlexion(const HingeLimit& hinge, float flexion) {
  const float lowest = hinge.axis.min_flexion_rad;
  const float lowStart = std::clamp(hinge.source_min_rad, lowest, lowest + kHingeMarginRad);
  const float low = approach(flexion, lowStart, lowest, true);
  const float highest = hinge.axis.max_flexion_rad;
  const float highStart = std::clamp(hinge.source_max_rad, highest - kHingeMarginRad, highest);
  return approach(low, highStart, highest, false);
}

void limitHinges(Clip& clip, const std::vector<HingeLimit>& limits) {
  std::vector<Transform> model;
  std::vector<int> changed;
  for (const HingeLimit& hinge : limits) {
    const IkChain& c = hinge.chain;
    for (int k = 0; k < clip.frameCount(); ++k) {
      const std::span<const Transform> local = framePose(clip, k);
      ancestorsToModel(clip.skeleton, local, c.end, model);
      const glm::vec3 axis = hingeAxisModel(hinge.axis, model[c.lower].rotation);
      const float flexion = hingeFlexion(model[c.upper].translation, model[c.lower].translation,
                                         model[c.end].translation, axis);
      const float limited = limitFlexion(hinge, flexion);
      if (limited == flexion) {
        continue;
      }
      // The lower joint turned about the model-space axis, written back as its local rotation.
      const glm::quat parent = model[clip.skeleton.parents[c.lower]].rotation;
      const glm::quat turned = glm::angleAxis(limited - flexion, axis) * model[c.lower].rotation;
      clip.local(k, c.lower).rotation = glm::normalize(glm::inverse(parent) * turned);
    }
    changed.push_back(c.lower);
  }
  clip.makeHemisphereContinuous(changed);
}

} // namespace emotionize
