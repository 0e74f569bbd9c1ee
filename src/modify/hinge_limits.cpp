#include "modify/hinge_limits.hpp"

#include <algorithm>
#include <cmath>

#include "core/pose.hpp"

namespace emotionize {
namespace {

struct HingeRoles {
  Role upper, lower, end;
};
constexpr HingeRoles kHingeRoles[] = {
    {Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot},
    {Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot},
    {Role::leftUpperArm, Role::leftLowerArm, Role::leftHand},
    {Role::rightUpperArm, Role::rightLowerArm, Role::rightHand},
};

// A chain whose mean bend normal is shorter than this (the sine of its typical flexion) is
// held too straight for its axis to be known.
const float kMinMeanBend = std::sin(glm::radians(3.0F));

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
    if (!isChain(source.skeleton, hinge.chain) || source.frameCount() == 0) {
      continue;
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
    if (glm::length(sum) < kMinMeanBend * static_cast<float>(source.frameCount())) {
      continue;
    }
    hinge.axis.in_lower = glm::normalize(sum);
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
