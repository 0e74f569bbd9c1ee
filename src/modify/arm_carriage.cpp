#include "modify/arm_carriage.hpp"

#include "modify/posture.hpp"

namespace emotionize {
namespace {

bool isElbow(Role role) {
  return role == Role::leftLowerArm || role == Role::rightLowerArm;
}

} // namespace

void applyArmCarriage(Clip& clip, const HumanoidMapping& mapping,
                      const std::vector<HingeLimit>& hinges, double elbow_flexion_deg,
                      double abduction_deg) {
  PostureOffset abduction;
  abduction.roll_deg = abduction_deg;
  applyOffsetGroups(clip, mapping, {{{Role::leftUpperArm, Role::rightUpperArm}, abduction}});
  if (elbow_flexion_deg == 0.0) {
    return;
  }
  // Turning the lower joint about its hinge axis (fixed in its own frame) changes the flexion
  // by exactly the angle turned (modify/hinge.hpp), so the offset is a right-multiplication.
  const auto angle = static_cast<float>(glm::radians(elbow_flexion_deg));
  std::vector<int> changed;
  for (const HingeLimit& hinge : hinges) {
    if (!isElbow(hinge.role)) {
      continue;
    }
    const glm::quat turn = glm::angleAxis(angle, hinge.axis.in_lower);
    const int joint = hinge.chain.lower;
    for (int k = 0; k < clip.frameCount(); ++k) {
      glm::quat& local = clip.local(k, joint).rotation;
      local = glm::normalize(local * turn);
    }
    changed.push_back(joint);
  }
  clip.makeHemisphereContinuous(changed);
}

} // namespace emotionize
