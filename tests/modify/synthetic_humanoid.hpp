#pragma once
// A small humanoid built in code for modifier tests: known joint axes, a hand-built mapping
// (character frame: up +Y, forward +Z, right -X, so the character's left is +X) and periods.

#include <cmath>
#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "segment/segmentation.hpp"

namespace emotionize::test {

struct SyntheticHumanoid {
  Clip clip;
  HumanoidMapping mapping;
  Segmentation segmentation;
};

inline glm::quat aboutX(float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0));
}

// 61 frames at 30 fps. The right arm swings about the character's right axis by
// swing_deg · cos (two full cycles), the right elbow bends by elbow_deg + 10 + 10 cos degrees
// (straight at one end of each swing for elbow_deg 0), the thighs swing in opposition, the
// hips bob by 2 cm.
// Periods: the four half-swings between the extremes (frames 0, 15, 30, 45, 60), alternately
// outgoing and incoming.
inline SyntheticHumanoid syntheticHumanoid(float swing_deg = 20.0F, float elbow_deg = 0.0F) {
  SyntheticHumanoid h;
  Skeleton& s = h.clip.skeleton;
  const auto add = [&](Role role, int parent, glm::vec3 offset) {
    const int joint = s.add(std::string(roleName(role)), parent, Transform{offset});
    h.mapping.roles[static_cast<int>(role)] = {joint, MatchSource::name};
    return joint;
  };
  const int hips = add(Role::hips, -1, {0.0F, 1.0F, 0.0F});
  const int spine = add(Role::spine, hips, {0.0F, 0.1F, 0.0F});
  const int chest = add(Role::chest, spine, {0.0F, 0.15F, 0.0F});
  const int upper = add(Role::upperChest, chest, {0.0F, 0.15F, 0.0F});
  const int neck = add(Role::neck, upper, {0.0F, 0.1F, 0.0F});
  const int head = add(Role::head, neck, {0.0F, 0.1F, 0.0F});
  s.add("headTop", head, Transform{{0.0F, 0.2F, 0.0F}});
  for (const float side : {1.0F, -1.0F}) {
    const bool left = side > 0.0F;
    const int shoulder =
        add(left ? Role::leftShoulder : Role::rightShoulder, upper, {side * 0.05F, 0.05F, 0.0F});
    const int upperArm =
        add(left ? Role::leftUpperArm : Role::rightUpperArm, shoulder, {side * 0.15F, 0.0F, 0.0F});
    const int lowerArm =
        add(left ? Role::leftLowerArm : Role::rightLowerArm, upperArm, {0.0F, -0.3F, 0.0F});
    add(left ? Role::leftHand : Role::rightHand, lowerArm, {0.0F, -0.25F, 0.0F});
    const int thigh =
        add(left ? Role::leftUpperLeg : Role::rightUpperLeg, hips, {side * 0.1F, -0.05F, 0.0F});
    const int shin = add(left ? Role::leftLowerLeg : Role::rightLowerLeg, thigh, {0, -0.45F, 0});
    const int foot = add(left ? Role::leftFoot : Role::rightFoot, shin, {0.0F, -0.45F, 0.0F});
    add(left ? Role::leftToes : Role::rightToes, foot, {0.0F, -0.05F, 0.12F});
  }
  h.mapping.frame.height_m = 1.8F;
  h.clip.name = "synthetic";
  h.clip.fps = 30.0;
  h.clip.resizeFrames(61);
  const int rightUpperArm = h.mapping.joint(Role::rightUpperArm);
  const int leftLeg = h.mapping.joint(Role::leftUpperLeg);
  const int rightLeg = h.mapping.joint(Role::rightUpperLeg);
  const int rightLowerArm = h.mapping.joint(Role::rightLowerArm);
  for (int k = 0; k < 61; ++k) {
    const float phase = 2.0F * 3.14159265F * static_cast<float>(k) / 30.0F;
    h.clip.local(k, rightUpperArm).rotation = aboutX(-swing_deg * std::cos(phase));
    h.clip.local(k, rightLowerArm).rotation = aboutX(-elbow_deg - 10.0F - 10.0F * std::cos(phase));
    h.clip.local(k, leftLeg).rotation = aboutX(-swing_deg * std::cos(phase));
    h.clip.local(k, rightLeg).rotation = aboutX(swing_deg * std::cos(phase));
    h.clip.local(k, hips).translation.y = 1.0F + 0.02F * std::cos(2.0F * phase);
  }
  h.segmentation.main_effector = Role::rightHand;
  const PeriodCategory categories[] = {PeriodCategory::outgoing, PeriodCategory::incoming};
  for (int i = 0; i < 4; ++i) {
    h.segmentation.periods.push_back({i * 15, (i + 1) * 15, categories[i % 2], 0.0F, 0.0F});
  }
  h.segmentation.loops = true; // two whole cycles: frame 60 repeats frame 0
  return h;
}

// A single period covering the whole clip.
inline Segmentation onePeriod(const Clip& clip, Role effector = Role::rightHand) {
  Segmentation s;
  s.main_effector = effector;
  s.periods.push_back({0, clip.frameCount() - 1, PeriodCategory::outgoing, 0.0F, 0.0F});
  return s;
}

// Distance between two unit quaternions as rotations (sign-insensitive, component-wise:
// precise near zero, unlike an angle from acos in float).
inline float quatDistance(const glm::quat& a, const glm::quat& b) {
  return std::min(glm::length(a - b), glm::length(a + b));
}

// Largest difference between two clips' joint transforms (rotation as quaternion components,
// sign-aligned; translation and scale in their units).
inline double maxDifference(const Clip& a, const Clip& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.frames.size() && i < b.frames.size(); ++i) {
    const Transform& x = a.frames[i];
    const glm::quat r = glm::dot(x.rotation, b.frames[i].rotation) < 0.0F ? -b.frames[i].rotation
                                                                          : b.frames[i].rotation;
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst, static_cast<double>(std::abs(x.rotation[c] - r[c])));
    }
    for (int c = 0; c < 3; ++c) {
      worst = std::max(
          worst, static_cast<double>(std::abs(x.translation[c] - b.frames[i].translation[c])));
      worst = std::max(worst, static_cast<double>(std::abs(x.scale[c] - b.frames[i].scale[c])));
    }
  }
  return worst;
}

} // namespace emotionize::test
