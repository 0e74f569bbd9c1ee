#pragma once
// The Bandai Namco rig's mapping, written by hand for segmentation tests (so they do not depend
// on the automatic mapper), with the character frame taken from the clip's first frame.

#include <algorithm>
#include <string>
#include <utility>

#include "core/pose.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize::test {

inline HumanoidMapping bandaiMapping(const Clip& clip) {
  HumanoidMapping m;
  const std::pair<Role, const char*> names[] = {{Role::hips, "Hips"},
                                                {Role::spine, "Spine"},
                                                {Role::chest, "Chest"},
                                                {Role::neck, "Neck"},
                                                {Role::head, "Head"},
                                                {Role::leftShoulder, "Shoulder_L"},
                                                {Role::leftUpperArm, "UpperArm_L"},
                                                {Role::leftLowerArm, "LowerArm_L"},
                                                {Role::leftHand, "Hand_L"},
                                                {Role::rightShoulder, "Shoulder_R"},
                                                {Role::rightUpperArm, "UpperArm_R"},
                                                {Role::rightLowerArm, "LowerArm_R"},
                                                {Role::rightHand, "Hand_R"},
                                                {Role::leftUpperLeg, "UpperLeg_L"},
                                                {Role::leftLowerLeg, "LowerLeg_L"},
                                                {Role::leftFoot, "Foot_L"},
                                                {Role::leftToes, "Toes_L"},
                                                {Role::rightUpperLeg, "UpperLeg_R"},
                                                {Role::rightLowerLeg, "LowerLeg_R"},
                                                {Role::rightFoot, "Foot_R"},
                                                {Role::rightToes, "Toes_R"}};
  for (const auto& [role, name] : names) {
    m.roles[static_cast<int>(role)] = {clip.skeleton.find(name), MatchSource::user};
  }
  // Frame 0 stands upright along +Y; right is the thigh-to-thigh line, level.
  const std::vector<Transform> pose = modelPose(clip, 0);
  const auto at = [&](Role role) { return pose[m.joint(role)].translation; };
  glm::vec3 lateral = at(Role::rightUpperLeg) - at(Role::leftUpperLeg);
  lateral.y = 0.0F;
  m.frame.up = {0.0F, 1.0F, 0.0F};
  m.frame.right = glm::normalize(lateral);
  m.frame.forward = glm::cross(m.frame.up, m.frame.right);
  const float floor = std::min(at(Role::leftToes).y, at(Role::rightToes).y);
  // The head joint sits about 12 cm below the top of the head on this rig.
  m.frame.height_m = at(Role::head).y + 0.12F - floor;
  return m;
}

} // namespace emotionize::test
