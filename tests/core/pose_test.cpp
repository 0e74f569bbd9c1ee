#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"

namespace emotionize {
namespace {

// Two branches off a rotated, scaled root, so a joint's model transform depends on its
// ancestors only and a wrong order or a sibling mixed in shows.
Skeleton branchedSkeleton() {
  Skeleton skeleton;
  const glm::quat turn = glm::angleAxis(0.7F, glm::normalize(glm::vec3{0.2F, 1.0F, 0.3F}));
  skeleton.add("root", -1, Transform{{0.1F, 0.9F, -0.2F}, turn, glm::vec3{1.5F}});
  skeleton.add("left", 0, Transform{{0.3F, 0.0F, 0.0F}, glm::conjugate(turn)});
  skeleton.add("right", 0, Transform{{-0.3F, 0.1F, 0.0F}, turn});
  skeleton.add("left_tip", 1, Transform{{0.0F, -0.4F, 0.2F}, turn * turn});
  skeleton.add("right_tip", 2, Transform{{0.0F, -0.5F, 0.0F}});
  return skeleton;
}

TEST(Pose, JointModelEqualsTheWholeSkeletonPassExactly) {
  const Skeleton skeleton = branchedSkeleton();
  std::vector<Transform> model;
  localToModel(skeleton, skeleton.rest, model);
  for (int j = 0; j < skeleton.size(); ++j) {
    const Transform one = jointModel(skeleton, skeleton.rest, j);
    EXPECT_EQ(one.translation, model[j].translation) << skeleton.names[j];
    EXPECT_EQ(one.rotation, model[j].rotation) << skeleton.names[j];
    EXPECT_EQ(one.scale, model[j].scale) << skeleton.names[j];
  }
  // Not the identity: the test would pass vacuously otherwise.
  EXPECT_GT(glm::length(model[3].translation - skeleton.rest[3].translation), 0.1F);
}

TEST(JointSubset, ClosesOverAncestorsInSkeletonOrderAndIgnoresUnmappedEntries) {
  const Skeleton skeleton = branchedSkeleton();
  const std::vector<int> read = {3, -1, 3};
  const JointSubset subset(skeleton, read);
  EXPECT_EQ(subset.joints(), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(subset.column(3), 2);
  EXPECT_EQ(subset.column(2), -1);
  EXPECT_FALSE(subset.contains(4));
  EXPECT_FALSE(subset.contains(-1));
}

TEST(JointSubset, ForwardKinematicsOverASubsetEqualsTheWholeSkeletonPassExactly) {
  const Skeleton skeleton = branchedSkeleton();
  Clip clip;
  clip.skeleton = skeleton;
  clip.fps = 30.0;
  clip.resizeFrames(3);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < skeleton.size(); ++j) {
      clip.local(k, j).rotation =
          glm::angleAxis(0.3F * static_cast<float>(k + j), glm::vec3{0.0F, 0.6F, 0.8F}) *
          skeleton.rest[j].rotation;
    }
  }
  const std::vector<int> read = {4, 1};
  const JointSubset subset(skeleton, read);
  const std::vector<glm::vec3> all = modelPositions(clip);
  const std::vector<glm::vec3> some = modelPositions(clip, subset);
  ASSERT_EQ(some.size(), 3U * static_cast<size_t>(subset.size()));
  for (int k = 0; k < 3; ++k) {
    std::vector<Transform> model;
    localToModel(skeleton, framePose(clip, k), subset, model);
    for (const int j : subset.joints()) {
      const Transform whole = jointModel(skeleton, framePose(clip, k), j);
      EXPECT_EQ(model[j].translation, whole.translation) << "frame " << k << ", joint " << j;
      EXPECT_EQ(model[j].rotation, whole.rotation) << "frame " << k << ", joint " << j;
      EXPECT_EQ(some[k * subset.size() + subset.column(j)], all[k * skeleton.size() + j]);
    }
    std::vector<Transform> path;
    ancestorsToModel(skeleton, framePose(clip, k), 3, path);
    for (const int j : {0, 1, 3}) {
      const Transform whole = jointModel(skeleton, framePose(clip, k), j);
      EXPECT_EQ(path[j].translation, whole.translation) << "frame " << k << ", joint " << j;
      EXPECT_EQ(path[j].rotation, whole.rotation) << "frame " << k << ", joint " << j;
    }
  }
}

TEST(JointSubset, ExtractedJointsKeepTheirModelTransformsExactly) {
  Clip clip;
  clip.skeleton = branchedSkeleton();
  clip.fps = 30.0;
  clip.resizeFrames(2);
  clip.local(1, 3).rotation = glm::angleAxis(0.5F, glm::vec3{0.0F, 0.0F, 1.0F});
  const std::vector<int> read = {3};
  const JointSubset subset(clip.skeleton, read);
  const Clip part = extractJoints(clip, subset);
  ASSERT_FALSE(part.validate().has_value()) << *part.validate();
  EXPECT_EQ(part.skeleton.names, (std::vector<std::string>{"root", "left", "left_tip"}));
  EXPECT_EQ(part.skeleton.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(part.frameCount(), 2);
  for (int k = 0; k < 2; ++k) {
    const Transform whole = jointModel(clip.skeleton, framePose(clip, k), 3);
    const Transform extracted = jointModel(part.skeleton, framePose(part, k), 2);
    EXPECT_EQ(extracted.translation, whole.translation) << k;
    EXPECT_EQ(extracted.rotation, whole.rotation) << k;
  }
}

TEST(JointSubset, SamplingASubsetEqualsSamplingTheWholePose) {
  Clip clip;
  clip.skeleton = branchedSkeleton();
  clip.fps = 30.0;
  clip.resizeFrames(2);
  for (int j = 0; j < clip.jointCount(); ++j) {
    clip.local(1, j).rotation = glm::angleAxis(0.9F, glm::vec3{1.0F, 0.0F, 0.0F});
    clip.local(1, j).translation += glm::vec3(0.2F);
  }
  const std::vector<int> read = {2};
  const JointSubset subset(clip.skeleton, read);
  std::vector<Transform> whole;
  std::vector<Transform> some;
  sampleLocalPose(clip, 0.4, whole);
  sampleLocalPose(clip, 0.4, subset, some);
  for (const int j : subset.joints()) {
    EXPECT_EQ(some[j].rotation, whole[j].rotation) << j;
    EXPECT_EQ(some[j].translation, whole[j].translation) << j;
  }
  EXPECT_NE(whole[2].rotation, clip.local(0, 2).rotation); // really interpolated
}

} // namespace
} // namespace emotionize
