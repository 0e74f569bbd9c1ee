#pragma once
// A small humanoid built in code for segmentation tests, with its mapping written by hand.
// Rest pose: standing, facing +Z, +Y up, 1.7 m tall, arms hanging; every rest rotation is the
// identity, so rotating UpperArm_R about X swings the right arm forward (negative angles) or
// back (positive angles).

#include <cmath>
#include <functional>
#include <optional>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize::test {

inline constexpr double kPi = 3.14159265358979323846;

struct SyntheticBody {
  Clip clip;
  HumanoidMapping mapping;
};

inline SyntheticBody standingBody(double fps, int frames) {
  SyntheticBody body;
  Skeleton& s = body.clip.skeleton;
  HumanoidMapping& m = body.mapping;
  auto add = [&](const char* name, int parent, glm::vec3 offset, std::optional<Role> role) {
    const int joint = s.add(name, parent, Transform{offset});
    if (role) {
      m.roles[static_cast<int>(*role)] = {joint, MatchSource::user};
    }
    return joint;
  };
  const int hips = add("Hips", -1, {0.0F, 0.95F, 0.0F}, Role::hips);
  const int spine = add("Spine", hips, {0.0F, 0.15F, 0.0F}, Role::spine);
  const int chest = add("Chest", spine, {0.0F, 0.15F, 0.0F}, Role::chest);
  const int neck = add("Neck", chest, {0.0F, 0.2F, 0.0F}, Role::neck);
  const int head = add("Head", neck, {0.0F, 0.1F, 0.0F}, Role::head);
  add("HeadTop", head, {0.0F, 0.15F, 0.0F}, std::nullopt);
  for (const bool left : {true, false}) {
    const float x = left ? 0.2F : -0.2F; // the character's left is +X when facing +Z
    const int upper = add(left ? "UpperArm_L" : "UpperArm_R", chest, {x, 0.15F, 0.0F},
                          left ? Role::leftUpperArm : Role::rightUpperArm);
    const int lower = add(left ? "LowerArm_L" : "LowerArm_R", upper, {0.0F, -0.3F, 0.0F},
                          left ? Role::leftLowerArm : Role::rightLowerArm);
    add(left ? "Hand_L" : "Hand_R", lower, {0.0F, -0.25F, 0.0F},
        left ? Role::leftHand : Role::rightHand);
    const int thigh = add(left ? "UpperLeg_L" : "UpperLeg_R", hips, {x * 0.5F, 0.0F, 0.0F},
                          left ? Role::leftUpperLeg : Role::rightUpperLeg);
    const int shin = add(left ? "LowerLeg_L" : "LowerLeg_R", thigh, {0.0F, -0.45F, 0.0F},
                         left ? Role::leftLowerLeg : Role::rightLowerLeg);
    add(left ? "Foot_L" : "Foot_R", shin, {0.0F, -0.42F, 0.0F},
        left ? Role::leftFoot : Role::rightFoot);
  }
  m.frame.height_m = 1.7F;
  body.clip.name = "synthetic";
  body.clip.fps = fps;
  body.clip.resizeFrames(frames);
  return body;
}

// Sets the rotation of `joint` about the X axis to angle(t) radians at every frame.
inline void animateAboutX(Clip& clip, int joint, const std::function<double(double)>& angle) {
  for (int k = 0; k < clip.frameCount(); ++k) {
    const auto a = static_cast<float>(angle(k / clip.fps));
    clip.local(k, joint).rotation = glm::angleAxis(a, glm::vec3(1.0F, 0.0F, 0.0F));
  }
  clip.makeHemisphereContinuous();
}

} // namespace emotionize::test
