#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "modify/two_bone_ik.hpp"

namespace emotionize {
namespace {

// A leg hanging from a hip at (0.1, 1, 0): thigh and shin 0.45 m each, knee bent forward (+Z)
// by `kneeBend` radians. Joints: 0 pelvis, 1 thigh, 2 [twist], 3 shin, 4 foot.
struct Leg {
  Skeleton skeleton;
  std::vector<Transform> local;
  int upper = 1;
  int lowerParent = 1;
  int lower = 2;
  int end = 3;
};

Leg makeLeg(float kneeBend, float thighLength = 0.45F, float shinLength = 0.45F,
            bool twistJoint = false) {
  Leg leg;
  leg.skeleton.add("pelvis", -1, Transform{{0.0F, 1.0F, 0.0F}});
  leg.skeleton.add("thigh", 0, Transform{{0.1F, 0.0F, 0.0F}});
  int shinParent = 1;
  if (twistJoint) {
    Transform twist{{0.0F, -0.5F * thighLength, 0.0F}};
    twist.rotation = glm::angleAxis(0.7F, glm::vec3(0.0F, 1.0F, 0.0F));
    shinParent = leg.skeleton.add("thigh_twist", 1, twist);
    leg.lowerParent = shinParent;
  }
  const float shinOffset = twistJoint ? 0.5F * thighLength : thighLength;
  // Under a twisted parent the offset is expressed in the twist joint's frame; it points along
  // the twist axis (Y) so the knee stays where it would be.
  leg.lower = leg.skeleton.add("shin", shinParent, Transform{{0.0F, -shinOffset, 0.0F}});
  leg.end = leg.skeleton.add("foot", leg.lower, Transform{{0.0F, -shinLength, 0.0F}});
  leg.local = leg.skeleton.rest;
  // Bend: thigh forward by half, shin back by the whole bend, so the knee points forward.
  leg.local[1].rotation = glm::angleAxis(-0.5F * kneeBend, glm::vec3(1.0F, 0.0F, 0.0F));
  leg.local[leg.lower].rotation = glm::angleAxis(kneeBend, glm::vec3(1.0F, 0.0F, 0.0F));
  return leg;
}

std::vector<Transform> model(const Leg& leg) {
  std::vector<Transform> out;
  localToModel(leg.skeleton, leg.local, out);
  return out;
}

TwoBoneIkInput inputFor(const Leg& leg, const glm::vec3& target, const glm::vec3& pole) {
  const std::vector<Transform> m = model(leg);
  return {m[0],   m[leg.upper], m[leg.lowerParent], m[leg.lower], m[leg.end],
          target, pole,         std::nullopt};
}

// Applies the solved locals and returns the new model pose (the real check: FK, not the
// solver's own end_position).
std::vector<Transform> apply(Leg& leg, const TwoBoneIkResult& result) {
  leg.local[leg.upper].rotation = result.upper_local;
  leg.local[leg.lower].rotation = result.lower_local;
  return model(leg);
}

bool finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

TEST(TwoBoneIk, ReachableTargetIsReachedExactly) {
  Leg leg = makeLeg(0.6F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 target = before[leg.end].translation + glm::vec3(0.05F, 0.1F, 0.08F);
  const TwoBoneIkResult result =
      solveTwoBoneIk(inputFor(leg, target, before[leg.lower].translation));
  EXPECT_TRUE(result.reached);
  EXPECT_LT(result.reach_error_m, 1e-5F);
  const std::vector<Transform> after = apply(leg, result);
  EXPECT_LT(glm::length(after[leg.end].translation - target), 1e-5F);
  // Bones keep their lengths (rotations only).
  EXPECT_NEAR(glm::length(after[leg.lower].translation - after[leg.upper].translation), 0.45F,
              1e-5F);
}

TEST(TwoBoneIk, KneeStaysInThePlaneOfThePoleOnItsSide) {
  Leg leg = makeLeg(0.8F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 hip = before[leg.upper].translation;
  const glm::vec3 knee = before[leg.lower].translation;
  const glm::vec3 target = before[leg.end].translation + glm::vec3(-0.1F, 0.12F, 0.15F);
  const TwoBoneIkResult result = solveTwoBoneIk(inputFor(leg, target, knee));
  ASSERT_TRUE(result.reached);
  const std::vector<Transform> after = apply(leg, result);
  const glm::vec3 planeNormal = glm::normalize(glm::cross(target - hip, knee - hip));
  const glm::vec3 newKnee = after[leg.lower].translation;
  EXPECT_NEAR(glm::dot(newKnee - hip, planeNormal), 0.0F, 1e-5F);
  // Same side of the hip->target line as the original knee (not flipped backwards).
  const glm::vec3 line = glm::normalize(target - hip);
  const glm::vec3 oldSide = (knee - hip) - glm::dot(knee - hip, line) * line;
  const glm::vec3 newSide = (newKnee - hip) - glm::dot(newKnee - hip, line) * line;
  EXPECT_GT(glm::dot(oldSide, newSide), 0.0F);
}

TEST(TwoBoneIk, KneeBendsForwardStillAHinge) {
  // The knee only turns about its hinge: the shin's local rotation stays about local X.
  Leg leg = makeLeg(0.5F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 target = before[leg.end].translation + glm::vec3(0.0F, 0.15F, 0.05F);
  const TwoBoneIkResult result =
      solveTwoBoneIk(inputFor(leg, target, before[leg.lower].translation));
  ASSERT_TRUE(result.reached);
  const glm::vec3 axis = glm::axis(result.lower_local);
  EXPECT_NEAR(std::abs(axis.x), 1.0F, 1e-4F);
  EXPECT_GT(glm::angle(result.lower_local), 0.5F); // bent further to shorten the leg
}

TEST(TwoBoneIk, UnreachableTargetStraightensTheLegTowardsIt) {
  Leg leg = makeLeg(0.6F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 hip = before[leg.upper].translation;
  const glm::vec3 target = hip + glm::vec3(0.3F, -1.2F, 0.2F);
  const TwoBoneIkResult result =
      solveTwoBoneIk(inputFor(leg, target, before[leg.lower].translation));
  EXPECT_FALSE(result.reached);
  EXPECT_NEAR(result.reach_error_m, glm::length(target - hip) - 0.9F, 1e-4F);
  const std::vector<Transform> after = apply(leg, result);
  const glm::vec3 foot = after[leg.end].translation;
  EXPECT_NEAR(glm::length(foot - hip), 0.9F, 1e-4F);
  EXPECT_LT(glm::length(glm::cross(glm::normalize(foot - hip), glm::normalize(target - hip))),
            1e-3F);
}

TEST(TwoBoneIk, StraightLegBendsTowardsThePole) {
  Leg leg = makeLeg(0.0F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 target = before[leg.end].translation + glm::vec3(0.0F, 0.2F, 0.0F);
  const glm::vec3 pole = before[leg.lower].translation + glm::vec3(0.0F, 0.0F, 0.3F);
  const TwoBoneIkResult result = solveTwoBoneIk(inputFor(leg, target, pole));
  ASSERT_TRUE(finite(result.upper_local) && finite(result.lower_local));
  EXPECT_TRUE(result.reached);
  const std::vector<Transform> after = apply(leg, result);
  EXPECT_LT(glm::length(after[leg.end].translation - target), 1e-5F);
  EXPECT_GT(after[leg.lower].translation.z - before[leg.lower].translation.z, 0.1F);
}

TEST(TwoBoneIk, StraightLegTargetOnTheLineWithPoleOnTheLineHasNoNan) {
  Leg leg = makeLeg(0.0F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 target = before[leg.end].translation + glm::vec3(0.0F, 0.3F, 0.0F);
  const TwoBoneIkResult result =
      solveTwoBoneIk(inputFor(leg, target, before[leg.lower].translation));
  ASSERT_TRUE(finite(result.upper_local) && finite(result.lower_local));
  EXPECT_TRUE(result.reached);
  const std::vector<Transform> after = apply(leg, result);
  EXPECT_LT(glm::length(after[leg.end].translation - target), 1e-5F);
}

TEST(TwoBoneIk, TargetOnTheHipFoldsAsFarAsPossibleWithoutNan) {
  Leg leg = makeLeg(0.4F, 0.45F, 0.40F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 hip = before[leg.upper].translation;
  const TwoBoneIkResult result = solveTwoBoneIk(inputFor(leg, hip, before[leg.lower].translation));
  ASSERT_TRUE(finite(result.upper_local) && finite(result.lower_local));
  EXPECT_NEAR(result.reach_error_m, 0.05F, 1e-4F); // |0.45 - 0.40|
}

TEST(TwoBoneIk, ZeroLengthShinAimsTheThighAlone) {
  Leg leg = makeLeg(0.3F, 0.45F, 0.0F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 hip = before[leg.upper].translation;
  const glm::vec3 target = hip + glm::vec3(0.0F, -0.3F, 0.3F);
  const TwoBoneIkResult result =
      solveTwoBoneIk(inputFor(leg, target, before[leg.lower].translation));
  ASSERT_TRUE(finite(result.upper_local) && finite(result.lower_local));
  const std::vector<Transform> after = apply(leg, result);
  const glm::vec3 foot = after[leg.end].translation;
  EXPECT_LT(glm::length(glm::cross(glm::normalize(foot - hip), glm::normalize(target - hip))),
            1e-4F);
  EXPECT_NEAR(result.reach_error_m, std::abs(glm::length(target - hip) - 0.45F), 1e-4F);
}

TEST(TwoBoneIk, TwoZeroLengthBonesChangeNothing) {
  Leg leg = makeLeg(0.3F, 0.0F, 0.0F);
  const std::vector<Transform> before = model(leg);
  const TwoBoneIkResult result = solveTwoBoneIk(
      inputFor(leg, before[leg.end].translation + glm::vec3(0.2F), before[leg.lower].translation));
  ASSERT_TRUE(finite(result.upper_local) && finite(result.lower_local));
  EXPECT_LT(angleBetween(result.upper_local, leg.local[leg.upper].rotation), 1e-5F);
  EXPECT_LT(angleBetween(result.lower_local, leg.local[leg.lower].rotation), 1e-5F);
  EXPECT_FALSE(result.reached);
}

TEST(TwoBoneIk, TwistJointBetweenThighAndShinIsRespected) {
  Leg leg = makeLeg(0.6F, 0.45F, 0.45F, true);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 target = before[leg.end].translation + glm::vec3(0.04F, 0.1F, -0.05F);
  const TwoBoneIkResult result =
      solveTwoBoneIk(inputFor(leg, target, before[leg.lower].translation));
  ASSERT_TRUE(result.reached);
  const std::vector<Transform> after = apply(leg, result);
  EXPECT_LT(glm::length(after[leg.end].translation - target), 1e-5F);
}

// The largest turn, degrees, of the knee's direction between consecutive solves of a nearly
// straight leg whose target wanders by millimetres around full reach. Each solve starts
// from the previous frame's result, as the foot lock does frame after frame.
float largestKneeTurn() {
  Leg leg = makeLeg(0.02F);
  const glm::vec3 hip = model(leg)[leg.upper].translation;
  const HingeAxis hinge{{1.0F, 0.0F, 0.0F}, 0.0F, glm::pi<float>()}; // makeLeg bends about X
  float largest = 0.0F;
  std::optional<glm::vec3> previous;
  for (int k = 0; k < 60; ++k) {
    const float phase = 0.4F * static_cast<float>(k);
    // Around the straight leg's reach (0.9 m), sometimes beyond it, 2 mm sideways.
    const glm::vec3 target =
        hip + glm::vec3(0.002F * std::sin(phase), -0.898F - 0.004F * std::cos(1.7F * phase),
                        0.002F * std::cos(phase));
    TwoBoneIkInput input = inputFor(leg, target, model(leg)[leg.lower].translation);
    input.hinge = hinge;
    input.pole = hip + glm::vec3(0.0F, -0.45F, 0.9F); // the source's knee points forward
    const std::vector<Transform> after = apply(leg, solveTwoBoneIk(input));
    const glm::vec3 line = glm::normalize(after[leg.end].translation - hip);
    // Where the knee points: the shin's hinge axis (X) crossed with the hip-foot line, defined
    // however straight the leg is (as quality/hinge.hpp measures it).
    const glm::vec3 direction =
        hingeBendDirection(line, after[leg.lower].rotation * glm::vec3(1.0F, 0.0F, 0.0F));
    if (previous) {
      largest = std::max(largest, glm::degrees(std::acos(
                                      std::clamp(glm::dot(direction, *previous), -1.0F, 1.0F))));
    }
    previous = direction;
  }
  return largest;
}

TEST(TwoBoneIk, NearlyStraightLegWithTheRigHingeTurnsLittleAsItsTargetWanders) {
  // Issue 12: at most 20 degrees per frame; with the rig's hinge and a pole from the source it
  // hardly turns at all, straight or not.
  const float turn = largestKneeTurn();
  EXPECT_LE(turn, 20.0F);
  EXPECT_LE(turn, 1.0F);
}

TEST(TwoBoneIk, RigHingeFoldsAboutItsAxisAndReachesExactly) {
  Leg leg = makeLeg(0.3F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 target = before[leg.end].translation + glm::vec3(0.03F, 0.12F, 0.05F);
  TwoBoneIkInput input = inputFor(leg, target, before[leg.lower].translation);
  input.hinge = HingeAxis{{1.0F, 0.0F, 0.0F}, 0.0F, glm::pi<float>()};
  const TwoBoneIkResult result = solveTwoBoneIk(input);
  ASSERT_TRUE(result.reached);
  const std::vector<Transform> after = apply(leg, result);
  EXPECT_LT(glm::length(after[leg.end].translation - target), 1e-5F);
  // The shin's rotation relative to the thigh stays about the hinge (local X).
  const glm::vec3 axis = glm::axis(result.lower_local);
  EXPECT_NEAR(std::abs(axis.x), 1.0F, 1e-4F);
}

TEST(TwoBoneIk, RigHingeNeverFoldsPastItsStraightestFlexion) {
  // A target beyond reach straightens the leg only as far as the hinge's range allows.
  Leg leg = makeLeg(0.6F);
  const std::vector<Transform> before = model(leg);
  const glm::vec3 hip = before[leg.upper].translation;
  TwoBoneIkInput input =
      inputFor(leg, hip + glm::vec3(0.0F, -1.2F, 0.0F), before[leg.lower].translation);
  input.hinge = HingeAxis{{1.0F, 0.0F, 0.0F}, 0.2F, glm::pi<float>()};
  const std::vector<Transform> after = apply(leg, solveTwoBoneIk(input));
  const glm::vec3 axis = after[leg.lower].rotation * glm::vec3(1.0F, 0.0F, 0.0F);
  EXPECT_NEAR(hingeFlexion(after[leg.upper].translation, after[leg.lower].translation,
                           after[leg.end].translation, axis),
              0.2F, 1e-4F);
}

TEST(RotationBetween, OppositeDirectionsMakeAHalfTurn) {
  const glm::vec3 from{0.0F, 1.0F, 0.0F};
  const glm::quat q = rotationBetween(from, -from);
  EXPECT_LT(glm::length(q * from + from), 1e-5F);
  EXPECT_LT(angleBetween(rotationBetween(from, glm::vec3(0.0F)), glm::quat(1, 0, 0, 0)), 1e-6F);
}

} // namespace
} // namespace emotionize
