// The acting modifiers on the synthetic humanoid (known axes; character frame up +Y, forward
// +Z, right -X): trunk flexion (modify/trunk_flexion.hpp), shoulders
// (modify/shoulder_offset.hpp), arm carriage (modify/arm_carriage.hpp), stride
// (modify/stride.hpp), and the chain's intensity 0 giving the input back with all of them set.

#include <cmath>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "emotion/prepared_clip.hpp"
#include "modify/arm_carriage.hpp"
#include "modify/chain.hpp"
#include "modify/hinge_limits.hpp"
#include "modify/shoulder_offset.hpp"
#include "modify/stride.hpp"
#include "modify/synthetic_humanoid.hpp"
#include "modify/trunk_flexion.hpp"

namespace emotionize {
namespace {

using test::aboutX;
using test::quatDistance;

glm::quat modelRotation(const Clip& clip, int frame, int joint) {
  return modelPose(clip, frame)[joint].rotation;
}
glm::vec3 modelPosition(const Clip& clip, int frame, int joint) {
  return modelPose(clip, frame)[joint].translation;
}

TEST(TrunkFlexion, TurnsTheNeckByTheWholeAngleAndKeepsHeadAndShoulders) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  Clip bent = h.clip;
  applyTrunkFlexion(bent, h.mapping, 12.0);
  const int neck = h.mapping.joint(Role::neck);
  const int chest = h.mapping.joint(Role::chest);
  const int head = h.mapping.joint(Role::head);
  const int shoulder = h.mapping.joint(Role::rightShoulder);
  for (const int k : {0, 17, 40}) {
    // Forward about the right axis (-X): a turn about +X by 12 degrees at the top of the
    // chain, 6 of them (two of four joints) at the chest.
    EXPECT_LT(
        quatDistance(modelRotation(bent, k, neck), aboutX(12.0F) * modelRotation(h.clip, k, neck)),
        1e-5F);
    EXPECT_LT(
        quatDistance(modelRotation(bent, k, chest), aboutX(6.0F) * modelRotation(h.clip, k, chest)),
        1e-5F);
    EXPECT_LT(quatDistance(modelRotation(bent, k, head), modelRotation(h.clip, k, head)), 1e-5F);
    EXPECT_LT(quatDistance(modelRotation(bent, k, shoulder), modelRotation(h.clip, k, shoulder)),
              1e-5F);
    // The head moved forward (+Z) and down.
    EXPECT_GT(modelPosition(bent, k, head).z, modelPosition(h.clip, k, head).z + 0.03F);
    EXPECT_LT(modelPosition(bent, k, head).y, modelPosition(h.clip, k, head).y);
  }
  Clip none = h.clip;
  applyTrunkFlexion(none, h.mapping, 0.0);
  EXPECT_EQ(test::maxDifference(none, h.clip), 0.0);
}

TEST(ShoulderOffset, RaisesAndProtractsTheShouldersWhileTheArmsKeepTheirDirection) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  Clip raised = h.clip;
  applyShoulderOffset(raised, h.mapping, 10.0, 8.0);
  for (const Role arm : {Role::leftUpperArm, Role::rightUpperArm}) {
    const int joint = h.mapping.joint(arm);
    for (const int k : {0, 25}) {
      const glm::vec3 before = modelPosition(h.clip, k, joint);
      const glm::vec3 after = modelPosition(raised, k, joint);
      EXPECT_GT(after.y, before.y + 0.01F) << roleName(arm); // raised
      EXPECT_GT(after.z, before.z + 0.01F) << roleName(arm); // forward
      EXPECT_LT(quatDistance(modelRotation(raised, k, joint), modelRotation(h.clip, k, joint)),
                1e-5F)
          << roleName(arm);
    }
  }
}

// Signed flexion of an elbow at frame k, about its hinge axis.
float elbowFlexion(const Clip& clip, const HingeLimit& elbow, int k) {
  const std::vector<Transform> model = modelPose(clip, k);
  const IkChain& c = elbow.chain;
  return hingeFlexion(model[c.upper].translation, model[c.lower].translation,
                      model[c.end].translation,
                      hingeAxisModel(elbow.axis, model[c.lower].rotation));
}

TEST(ArmCarriage, BendsEachElbowAboutItsOwnHingeByTheAngle) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  const std::vector<HingeLimit> hinges = measureHingeLimits(h.clip, h.mapping);
  Clip carried = h.clip;
  applyArmCarriage(carried, h.mapping, hinges, 15.0, 0.0);
  // The right elbow bends in the source (a measured axis); the left is straight throughout
  // (the anatomical axis, modify/hinge_limits.hpp): both bend by the angle.
  for (const Role role : {Role::rightLowerArm, Role::leftLowerArm}) {
    const auto elbow = std::find_if(hinges.begin(), hinges.end(),
                                    [&](const HingeLimit& l) { return l.role == role; });
    ASSERT_NE(elbow, hinges.end()) << roleName(role);
    for (int k = 0; k < h.clip.frameCount(); k += 7) {
      EXPECT_NEAR(elbowFlexion(carried, *elbow, k) - elbowFlexion(h.clip, *elbow, k),
                  glm::radians(15.0F), 1e-4F)
          << roleName(role) << " frame " << k;
    }
  }
}

TEST(ArmCarriage, AbductionLiftsBothArmsAwayFromTheBody) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  Clip spread = h.clip;
  applyArmCarriage(spread, h.mapping, measureHingeLimits(h.clip, h.mapping), 0.0, 20.0);
  const int leftHand = h.mapping.joint(Role::leftHand);
  const int rightHand = h.mapping.joint(Role::rightHand);
  // The character's left is +X: its hand moves to +X, the right hand to -X, both up.
  EXPECT_GT(modelPosition(spread, 5, leftHand).x, modelPosition(h.clip, 5, leftHand).x + 0.1F);
  EXPECT_LT(modelPosition(spread, 5, rightHand).x, modelPosition(h.clip, 5, rightHand).x - 0.1F);
  EXPECT_GT(modelPosition(spread, 5, leftHand).y, modelPosition(h.clip, 5, leftHand).y);
}

// The synthetic humanoid walking 1 m along +Z over its 61 frames.
test::SyntheticHumanoid travelling() {
  test::SyntheticHumanoid h = test::syntheticHumanoid();
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    h.clip.local(k, hips).translation.z = static_cast<float>(k) / 60.0F;
  }
  h.segmentation.loops = false;
  h.segmentation.action.action = ActionClass::locomotion;
  h.segmentation.contacts = {{Side::left, 0, 10}, {Side::right, 20, 30}, {Side::left, 40, 50}};
  return h;
}

TEST(Stride, ScalesTheHorizontalTravelAndMovesEachFootprintByItsMiddle) {
  const test::SyntheticHumanoid h = travelling();
  Clip longer = h.clip;
  const StrideShift shift = applyStride(longer, h.mapping, h.segmentation, {}, 1.5);
  ASSERT_EQ(shift.per_frame.size(), 61U);
  const int hips = h.mapping.joint(Role::hips);
  for (const int k : {0, 13, 60}) {
    const glm::vec3 before = modelPosition(h.clip, k, hips);
    const glm::vec3 after = modelPosition(longer, k, hips);
    EXPECT_NEAR(after.z, 1.5F * before.z, 1e-5F);
    EXPECT_NEAR(after.y, before.y, 1e-6F); // the bob is kept
    EXPECT_NEAR(after.x, before.x, 1e-6F);
  }
  // Contact 20-30: the middle is frame 25, 25/60 m travelled, half of it added.
  EXPECT_NEAR(footprintShift(shift, h.segmentation.contacts[1]).z, 0.5F * 25.0F / 60.0F, 1e-5F);
  Clip same = h.clip;
  EXPECT_TRUE(applyStride(same, h.mapping, h.segmentation, {}, 1.0).per_frame.empty());
  EXPECT_EQ(test::maxDifference(same, h.clip), 0.0);
  EXPECT_EQ(footprintShift({}, h.segmentation.contacts[1]), glm::vec3(0.0F));
}

EmotionProfile actingProfile() {
  EmotionProfile p;
  p.name = "acted";
  p.acting = {12.0, 15.0, 10.0, 6.0, 5.0, 1.4};
  return p;
}

TEST(ActingChain, IntensityZeroGivesTheInputBackAndOneChangesIt) {
  const test::SyntheticHumanoid h = travelling();
  Result<PreparedClip> input = prepareClip(h.clip, h.mapping, h.segmentation);
  ASSERT_TRUE(input.ok()) << input.error().message();
  ChainOptions none;
  none.intensity = 0.0;
  Result<EmotionResult> zero = applyEmotion(*input, actingProfile(), none);
  ASSERT_TRUE(zero.ok()) << zero.error().message();
  EXPECT_LT(test::maxDifference(zero->clip, h.clip), 1e-6);
  EXPECT_TRUE(zero->stride.per_frame.empty());

  // At intensity 1 each acting domain changes the clip alone.
  for (const Domain d : {Domain::trunk, Domain::shoulders, Domain::arms, Domain::stride}) {
    ChainOptions only;
    only.domains = {d};
    Result<EmotionResult> one = applyEmotion(*input, actingProfile(), only);
    ASSERT_TRUE(one.ok());
    EXPECT_GT(test::maxDifference(one->clip, h.clip), 1e-3) << domainName(d);
    EXPECT_EQ(one->summary.action_class, ActionClass::locomotion);
  }
}

TEST(ActingChain, TheStrideRunsOnLocomotionOnlyAndNotWithKeepPath) {
  test::SyntheticHumanoid h = travelling();
  const int hips = h.mapping.joint(Role::hips);
  ChainOptions stride;
  stride.domains = {Domain::stride};
  {
    Result<PreparedClip> walk = prepareClip(h.clip, h.mapping, h.segmentation);
    ASSERT_TRUE(walk.ok());
    Result<EmotionResult> out = applyEmotion(*walk, actingProfile(), stride);
    ASSERT_TRUE(out.ok());
    EXPECT_NEAR(modelPosition(out->clip, 60, hips).z, 1.4F, 1e-4F);
    EXPECT_EQ(out->stride.per_frame.size(), 61U);
    ChainOptions kept = stride;
    kept.keep_path = true;
    Result<EmotionResult> same = applyEmotion(*walk, actingProfile(), kept);
    ASSERT_TRUE(same.ok());
    EXPECT_NEAR(modelPosition(same->clip, 60, hips).z, 1.0F, 1e-5F);
    EXPECT_TRUE(same->stride.per_frame.empty());
  }
  h.segmentation.action.action = ActionClass::gesture;
  Result<PreparedClip> gesture = prepareClip(h.clip, h.mapping, h.segmentation);
  ASSERT_TRUE(gesture.ok());
  Result<EmotionResult> out = applyEmotion(*gesture, actingProfile(), stride);
  ASSERT_TRUE(out.ok());
  EXPECT_NEAR(modelPosition(out->clip, 60, hips).z, 1.0F, 1e-5F);
  EXPECT_EQ(out->summary.action_class, ActionClass::gesture);
}

TEST(ActingChain, TheClipsClassPicksItsSection) {
  test::SyntheticHumanoid h = travelling();
  EmotionProfile p;
  p.name = "sectioned";
  p.section(ActionClass::locomotion) = {true, {{"/trunk/flexion_deg", 20.0}}, {}};
  ChainOptions trunk;
  trunk.domains = {Domain::trunk};
  const int head = h.mapping.joint(Role::head);
  Result<PreparedClip> walk = prepareClip(h.clip, h.mapping, h.segmentation);
  ASSERT_TRUE(walk.ok());
  Result<EmotionResult> bent = applyEmotion(*walk, p, trunk);
  ASSERT_TRUE(bent.ok());
  EXPECT_TRUE(bent->summary.section_applied);
  EXPECT_GT(modelPosition(bent->clip, 0, head).z, modelPosition(h.clip, 0, head).z + 0.05F);
  h.segmentation.action.action = ActionClass::gesture;
  Result<PreparedClip> gesture = prepareClip(h.clip, h.mapping, h.segmentation);
  ASSERT_TRUE(gesture.ok());
  Result<EmotionResult> upright = applyEmotion(*gesture, p, trunk);
  ASSERT_TRUE(upright.ok());
  EXPECT_FALSE(upright->summary.section_applied);
  EXPECT_LT(test::maxDifference(upright->clip, h.clip), 1e-6);
}

} // namespace
} // namespace emotionize
