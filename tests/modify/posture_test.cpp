#include <gtest/gtest.h>

#include <algorithm>

#include "core/pose.hpp"
#include "modify/posture.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::maxDifference;
using test::syntheticHumanoid;

glm::vec3 modelPosition(const Clip& clip, int frame, int joint) {
  return modelPose(clip, frame)[joint].translation;
}

// Pitch (degrees, positive towards +Z = forward) of a direction about the -X = right axis.
float pitchOf(const glm::vec3& d) {
  return glm::degrees(std::atan2(d.z, d.y));
}

TEST(Posture, ZeroOffsetsAreTheIdentity) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  PostureSettings settings;
  settings[PostureGroup::head].compensate_children = true;
  applyPosture(clip, h.mapping, settings);
  EXPECT_EQ(maxDifference(clip, h.clip), 0.0);
}

TEST(Posture, HeadPitchBendsTheHeadForwardByThatAngle) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  PostureSettings settings;
  settings[PostureGroup::head].pitch_deg = 15.0;
  applyPosture(clip, h.mapping, settings);
  const int head = h.mapping.joint(Role::head);
  const int top = clip.skeleton.find("headTop");
  for (const int k : {0, 13, 60}) {
    const glm::vec3 d = modelPosition(clip, k, top) - modelPosition(clip, k, head);
    EXPECT_NEAR(pitchOf(d), 15.0F, 1e-3F) << "frame " << k;
    EXPECT_GT(d.z, 0.0F); // forward
  }
  // The rest of the body is untouched.
  EXPECT_EQ(clip.local(5, h.mapping.joint(Role::neck)).rotation,
            h.clip.local(5, h.mapping.joint(Role::neck)).rotation);
}

// The mapper's frame may lean (measured in a rest pose leaning sideways): the offset is still
// about the levelled right axis, so the head bends straight forward against the vertical, as
// the report measures it.
TEST(Posture, HeadPitchIsAgainstTheVerticalWhenTheMappingFrameLeans) {
  auto h = syntheticHumanoid();
  const glm::quat lean = glm::angleAxis(glm::radians(5.0F), h.mapping.frame.forward);
  h.mapping.frame.up = lean * h.mapping.frame.up;
  h.mapping.frame.right = lean * h.mapping.frame.right;
  Clip clip = h.clip;
  PostureSettings settings;
  settings[PostureGroup::head].pitch_deg = 15.0;
  applyPosture(clip, h.mapping, settings);
  const int head = h.mapping.joint(Role::head);
  const int top = clip.skeleton.find("headTop");
  for (const int k : {0, 13, 60}) {
    const glm::vec3 d = modelPosition(clip, k, top) - modelPosition(clip, k, head);
    EXPECT_NEAR(pitchOf(d), 15.0F, 1e-3F) << "frame " << k;
    EXPECT_NEAR(d.x, 0.0F, 1e-5F) << "frame " << k; // no sideways turn
  }
}

TEST(Posture, SpineOffsetIsSpreadOverTheMappedSpineJoints) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  PostureSettings settings;
  settings[PostureGroup::spine].pitch_deg = 9.0;
  applyPosture(clip, h.mapping, settings);
  for (const Role role : {Role::spine, Role::chest, Role::upperChest}) {
    const glm::quat local = clip.local(0, h.mapping.joint(role)).rotation;
    EXPECT_NEAR(glm::degrees(angleBetween(local, glm::quat(1, 0, 0, 0))), 3.0F, 1e-3F);
  }
  const glm::vec3 top = modelPosition(clip, 0, h.mapping.joint(Role::neck)) -
                        modelPosition(clip, 0, h.mapping.joint(Role::upperChest));
  EXPECT_NEAR(pitchOf(top), 9.0F, 1e-3F);
}

TEST(Posture, SameAnatomicalResultWhateverTheJointAxes) {
  // The same body, but the head joint's local frame is turned 90 degrees about Z in its rest
  // pose (as rigs from different tools are): the model-space result must not change.
  const auto h = syntheticHumanoid();
  Clip turned = h.clip;
  const int head = h.mapping.joint(Role::head);
  const int top = turned.skeleton.find("headTop");
  const glm::quat axes = glm::angleAxis(glm::radians(90.0F), glm::vec3(0, 0, 1));
  for (int k = 0; k < turned.frameCount(); ++k) {
    turned.local(k, head).rotation = turned.local(k, head).rotation * axes;
    turned.local(k, top).translation = glm::inverse(axes) * turned.local(k, top).translation;
  }
  PostureSettings settings;
  settings[PostureGroup::head].pitch_deg = 12.0;
  settings[PostureGroup::head].roll_deg = 5.0;
  Clip plain = h.clip;
  applyPosture(plain, h.mapping, settings);
  applyPosture(turned, h.mapping, settings);
  const glm::vec3 a = modelPosition(plain, 20, top);
  const glm::vec3 b = modelPosition(turned, 20, top);
  EXPECT_LT(glm::distance(a, b), 1e-5F);
}

TEST(Posture, CompensationKeepsTheChildOrientation) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  PostureSettings settings;
  settings[PostureGroup::neck].pitch_deg = 20.0;
  settings[PostureGroup::neck].compensate_children = true;
  applyPosture(clip, h.mapping, settings);
  const int head = h.mapping.joint(Role::head);
  const glm::quat before = modelPose(h.clip, 10)[head].rotation;
  const glm::quat after = modelPose(clip, 10)[head].rotation;
  EXPECT_LT(test::quatDistance(before, after), 1e-5F);
  // The head moved with the neck, only its orientation was kept.
  EXPECT_GT(modelPosition(clip, 10, head).z, modelPosition(h.clip, 10, head).z + 0.01F);
}

TEST(Posture, ArmSpreadIsMirrored) {
  const auto h = syntheticHumanoid(0.0F);
  Clip clip = h.clip;
  PostureSettings settings;
  settings[PostureGroup::upper_arms].roll_deg = 30.0;
  applyPosture(clip, h.mapping, settings);
  // The elbows (the right forearm is bent, so the hands are not symmetric).
  const glm::vec3 left = modelPosition(clip, 0, h.mapping.joint(Role::leftLowerArm));
  const glm::vec3 right = modelPosition(clip, 0, h.mapping.joint(Role::rightLowerArm));
  const glm::vec3 leftBefore = modelPosition(h.clip, 0, h.mapping.joint(Role::leftLowerArm));
  // The character's left is +X: the left elbow moves further left, the right one further right.
  EXPECT_GT(left.x, leftBefore.x + 0.1F);
  EXPECT_NEAR(left.x, -right.x, 1e-5F);
  EXPECT_NEAR(left.y, right.y, 1e-5F);
  EXPECT_GT(left.y, leftBefore.y);
}

TEST(Posture, OffsetTurnsWithTheCharactersHeading) {
  // The whole body turned 90 degrees to its left (hips yaw about +Y): "forward" is now +X.
  const auto h = syntheticHumanoid(0.0F);
  Clip clip = h.clip;
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < clip.frameCount(); ++k) {
    const float yaw = 90.0F * static_cast<float>(k) / 60.0F;
    clip.local(k, hips).rotation = glm::angleAxis(glm::radians(yaw), glm::vec3(0, 1, 0));
  }
  PostureSettings settings;
  settings[PostureGroup::head].pitch_deg = 10.0;
  applyPosture(clip, h.mapping, settings);
  const int head = h.mapping.joint(Role::head);
  const int top = clip.skeleton.find("headTop");
  const glm::vec3 d = modelPosition(clip, 60, top) - modelPosition(clip, 60, head);
  EXPECT_NEAR(glm::degrees(std::atan2(d.x, d.y)), 10.0F, 1e-2F);
  EXPECT_NEAR(d.z, 0.0F, 1e-5F);
}

TEST(Posture, OnlyTheGroupsAndCompensatedChildrenChangeAndTracksStayContinuous) {
  // The body turns (hips yaw) so the compensation reads the hips, the spine's anchor.
  const auto h = syntheticHumanoid();
  Clip input = h.clip;
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < input.frameCount(); ++k) {
    const float yaw = 200.0F * static_cast<float>(k) / 60.0F; // past 180: w changes sign
    input.local(k, hips).rotation = glm::angleAxis(glm::radians(yaw), glm::vec3(0, 1, 0));
  }
  input.makeHemisphereContinuous();
  Clip clip = input;
  PostureSettings settings;
  settings[PostureGroup::spine].pitch_deg = 15.0;
  settings[PostureGroup::spine].compensate_children = true;
  applyPosture(clip, h.mapping, settings);
  ASSERT_FALSE(clip.validate().has_value()) << *clip.validate();
  Clip realigned = clip;
  realigned.makeHemisphereContinuous();
  EXPECT_EQ(maxDifference(realigned, clip), 0.0);
  const std::vector<int> rewritten = {
      h.mapping.joint(Role::spine),        h.mapping.joint(Role::chest),
      h.mapping.joint(Role::upperChest),   h.mapping.joint(Role::neck),
      h.mapping.joint(Role::leftShoulder), h.mapping.joint(Role::rightShoulder)};
  for (int j = 0; j < clip.jointCount(); ++j) {
    if (std::find(rewritten.begin(), rewritten.end(), j) != rewritten.end()) {
      continue;
    }
    for (int k = 0; k < clip.frameCount(); ++k) {
      ASSERT_EQ(clip.local(k, j).rotation, input.local(k, j).rotation)
          << clip.skeleton.names[j] << " frame " << k;
    }
  }
  // The compensated children keep their model orientation (the hips, above the group, did not
  // change).
  for (const Role child : {Role::neck, Role::leftShoulder}) {
    const int joint = h.mapping.joint(child);
    for (const int k : {0, 30, 60}) {
      EXPECT_LT(test::quatDistance(modelPose(clip, k)[joint].rotation,
                                   modelPose(input, k)[joint].rotation),
                1e-5F)
          << roleName(child) << " frame " << k;
    }
  }
  const int chest = h.mapping.joint(Role::upperChest);
  EXPECT_GT(
      test::quatDistance(modelPose(clip, 30)[chest].rotation, modelPose(input, 30)[chest].rotation),
      0.1F);
}

} // namespace
} // namespace emotionize
