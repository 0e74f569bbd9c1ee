#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/pose.hpp"
#include "emotion/amplitude.hpp"
#include "modify/bounce.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::aboutX;
using test::syntheticHumanoid;

// The synthetic walker with its left knee bending 25..55 degrees in step with the hips' bob
// (straightest when the hips are highest, deepest when they are lowest, so a larger bounce
// would overstretch the leg and fold the knee) and its left foot planted throughout.
test::SyntheticHumanoid plantedStance() {
  auto h = syntheticHumanoid();
  const int knee = h.mapping.joint(Role::leftLowerLeg);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    const float phase = 2.0F * 3.14159265F * static_cast<float>(k) / 15.0F;
    h.clip.local(k, knee).rotation = aboutX(40.0F - 15.0F * std::cos(phase));
  }
  h.segmentation.contacts.push_back({Side::left, 0, h.clip.frameCount() - 1});
  return h;
}

double hipToAnkle(const Clip& clip, const HumanoidMapping& mapping, int frame,
                  const glm::vec3& ankle) {
  return glm::distance(modelPose(clip, frame)[mapping.joint(Role::leftUpperLeg)].translation,
                       ankle);
}

TEST(Bounce, APlantedLegIsNeitherOverstretchedNorFoldedMuchDeeperThanTheSource) {
  const auto h = plantedStance();
  const int hip = h.mapping.joint(Role::leftUpperLeg);
  const int ankle = h.mapping.joint(Role::leftFoot);
  const double length = 0.9; // thigh 0.45 + shin 0.45
  std::vector<glm::vec3> ankles;
  double longest = 0.0;
  double shortest = 1e9;
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    const std::vector<Transform> pose = modelPose(h.clip, k);
    ankles.push_back(pose[ankle].translation);
    const double d = glm::distance(pose[hip].translation, pose[ankle].translation);
    longest = std::max(longest, d);
    shortest = std::min(shortest, d);
  }
  ASSERT_LT(longest, kMaxLegReach * length); // the source leaves room to rise
  Clip clip = h.clip;
  scaleBounce(clip, h.mapping, h.segmentation, 4.0);
  // The foot stays where the source has it (the foot lock holds it there): its leg reaches,
  // and its knee folds at most kMaxExtraKneeFold deeper than the source's deepest.
  const double reach = kMaxLegReach * length;
  const double a2 = 0.45 * 0.45;
  const double deepest = std::acos((shortest * shortest - 2.0 * a2) / (2.0 * a2));
  const double folded = std::sqrt(2.0 * a2 + 2.0 * a2 * std::cos(deepest + kMaxExtraKneeFold));
  std::vector<double> before;
  std::vector<double> after;
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < clip.frameCount(); ++k) {
    const double d = hipToAnkle(clip, h.mapping, k, ankles[k]);
    EXPECT_LE(d, reach + 1e-5) << "frame " << k;
    EXPECT_GE(d, folded - 1e-5) << "frame " << k;
    EXPECT_LT(folded, shortest);
    before.push_back(h.clip.local(k, hips).translation.y);
    after.push_back(clip.local(k, hips).translation.y);
  }
  // Still a larger bounce (the knee may fold 5 degrees deeper), but far from the asked 4x.
  EXPECT_GT(scalarAmplitude(after), 1.1 * scalarAmplitude(before));
  EXPECT_LT(scalarAmplitude(after), 2.0 * scalarAmplitude(before));
}

TEST(Bounce, WithoutAPlantedFootTheBounceIsTheAskedOne) {
  auto h = plantedStance();
  h.segmentation.contacts.clear();
  Clip clip = h.clip;
  scaleBounce(clip, h.mapping, test::onePeriod(h.clip), 4.0);
  const int hips = h.mapping.joint(Role::hips);
  std::vector<double> before;
  for (int k = 0; k < clip.frameCount(); ++k) {
    before.push_back(h.clip.local(k, hips).translation.y);
  }
  const double mean = pathWeightedMean(before).mean;
  for (int k = 0; k < clip.frameCount(); ++k) {
    EXPECT_NEAR(clip.local(k, hips).translation.y - mean, 4.0 * (before[k] - mean), 1e-5);
  }
}

TEST(Bounce, ALoopStaysALoopWhenOnlyItsStartIsPlanted) {
  // The synthetic swing loops (frame 60 repeats frame 0); the left foot is planted over the
  // first third only, so the reach bounds the start and not the end: the eased bound wraps
  // round the seam, so both ends are bounded alike and still meet.
  auto h = plantedStance();
  h.segmentation.contacts = {{Side::left, 0, 20}};
  ASSERT_TRUE(h.segmentation.loops);
  Clip clip = h.clip;
  scaleBounce(clip, h.mapping, h.segmentation, 4.0);
  const int hips = h.mapping.joint(Role::hips);
  const int last = clip.frameCount() - 1;
  EXPECT_NEAR(clip.local(0, hips).translation.y, clip.local(last, hips).translation.y, 1e-5);
  // The bound holds over the planted start: somewhere there the hips move less than the
  // unbounded 4x would.
  Clip unbounded = h.clip;
  Segmentation free = h.segmentation;
  free.contacts.clear();
  scaleBounce(unbounded, h.mapping, free, 4.0);
  double largestCut = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const double source = h.clip.local(k, hips).translation.y;
    largestCut = std::max(largestCut, std::abs(unbounded.local(k, hips).translation.y - source) -
                                          std::abs(clip.local(k, hips).translation.y - source));
  }
  EXPECT_GT(largestCut, 1e-3);
}

TEST(Bounce, HeightIsAlongTheCharactersVerticalForAZUpClip) {
  // The synthetic walker turned so that its up is +Z (a BVH from Blender before the upright
  // turn): the bounce must move the hips along Z, never sideways along Y.
  auto h = syntheticHumanoid();
  const glm::quat turn = glm::angleAxis(glm::radians(90.0F), glm::vec3(1, 0, 0)); // +Y -> +Z
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    Transform& root = h.clip.local(k, hips);
    root.translation = turn * root.translation;
    root.rotation = turn * root.rotation;
  }
  h.mapping.frame.up = glm::vec3(0, 0, 1);
  Clip clip = h.clip;
  scaleBounce(clip, h.mapping, test::onePeriod(h.clip), 2.0);
  std::vector<double> before;
  for (int k = 0; k < clip.frameCount(); ++k) {
    before.push_back(h.clip.local(k, hips).translation.z);
  }
  const double mean = pathWeightedMean(before).mean;
  for (int k = 0; k < clip.frameCount(); ++k) {
    EXPECT_NEAR(clip.local(k, hips).translation.z - mean, 2.0 * (before[k] - mean), 1e-5);
    EXPECT_NEAR(clip.local(k, hips).translation.y, h.clip.local(k, hips).translation.y, 1e-6);
    EXPECT_NEAR(clip.local(k, hips).translation.x, h.clip.local(k, hips).translation.x, 1e-6);
  }
}

} // namespace
} // namespace emotionize
