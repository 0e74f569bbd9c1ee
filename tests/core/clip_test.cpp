#include <cmath>

#include <gtest/gtest.h>

#include "core/clip.hpp"
#include "core/pose.hpp"

namespace emotionize {
namespace {

Clip twoJointClip() {
  Clip clip;
  clip.name = "arm";
  clip.fps = 10.0;
  clip.skeleton.add("root", -1, Transform{});
  clip.skeleton.add("tip", 0, Transform{{1.0F, 0.0F, 0.0F}});
  clip.resizeFrames(3);
  return clip;
}

TEST(Clip, ValidClipHasNoProblem) {
  const Clip clip = twoJointClip();
  EXPECT_EQ(clip.frameCount(), 3);
  EXPECT_DOUBLE_EQ(clip.duration(), 0.2);
  EXPECT_FALSE(clip.validate().has_value());
}

TEST(Clip, TimeIsComputedFromFrameIndex) {
  Clip clip = twoJointClip();
  clip.fps = 30.0;
  clip.start_time_s = 1.5;
  EXPECT_DOUBLE_EQ(clip.timeOf(30), 2.5);
}

TEST(Clip, ValidateNamesNonUnitQuaternion) {
  Clip clip = twoJointClip();
  clip.local(1, 1).rotation = glm::quat(2.0F, 0.0F, 0.0F, 0.0F);
  const auto problem = clip.validate();
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem, "frame 1, joint 'tip': rotation is not a unit quaternion (length 2.000000)");
}

TEST(Clip, ValidateNamesHemisphereFlipAndMakeContinuousFixesIt) {
  Clip clip = twoJointClip();
  clip.local(2, 0).rotation = -clip.local(1, 0).rotation;
  ASSERT_TRUE(clip.validate().has_value());
  EXPECT_NE(clip.validate()->find("flips hemisphere"), std::string::npos);
  clip.makeHemisphereContinuous();
  EXPECT_FALSE(clip.validate().has_value());
}

TEST(Clip, MakeContinuousForSomeJointsFlipsOnlyThem) {
  Clip clip = twoJointClip();
  clip.local(1, 0).rotation = -clip.local(1, 0).rotation;
  clip.local(2, 1).rotation = -clip.local(2, 1).rotation;
  const std::vector<int> tip = {-1, 1};
  clip.makeHemisphereContinuous(tip);
  EXPECT_GT(glm::dot(clip.local(2, 1).rotation, clip.local(1, 1).rotation), 0.0F);
  EXPECT_LT(glm::dot(clip.local(1, 0).rotation, clip.local(0, 0).rotation), 0.0F); // not asked
  const std::vector<int> root = {0};
  clip.makeHemisphereContinuous(root);
  EXPECT_FALSE(clip.validate().has_value());
}

TEST(Clip, ValidateRejectsParentAfterChild) {
  Clip clip = twoJointClip();
  clip.skeleton.parents[0] = 1;
  ASSERT_TRUE(clip.validate().has_value());
  EXPECT_NE(clip.validate()->find("joint 'root' has parent 1"), std::string::npos);
}

TEST(Pose, ForwardKinematicsComposesParentRotation) {
  Clip clip = twoJointClip();
  clip.local(1, 0).rotation = glm::angleAxis(glm::radians(90.0F), glm::vec3(0, 1, 0));
  const std::vector<glm::vec3> positions = modelPositions(clip);
  const glm::vec3 tip = positions[1 * 2 + 1];
  EXPECT_NEAR(tip.x, 0.0F, 1e-6F);
  EXPECT_NEAR(tip.z, -1.0F, 1e-6F);
}

TEST(Pose, SamplingInterpolatesBetweenFrames) {
  Clip clip = twoJointClip();
  clip.local(1, 0).translation = {2.0F, 0.0F, 0.0F};
  std::vector<Transform> pose;
  sampleLocalPose(clip, 0.5, pose);
  EXPECT_FLOAT_EQ(pose[0].translation.x, 1.0F);
  sampleLocalPose(clip, 10.0, pose); // clamped to the last frame
  EXPECT_FLOAT_EQ(pose[0].translation.x, 0.0F);
}

TEST(Clip, ContinuityForSomeJointsEqualsTheFullPassWhenTheOthersAreContinuous) {
  Clip clip = twoJointClip();
  clip.resizeFrames(5);
  for (int k = 0; k < clip.frameCount(); ++k) {
    const float angle = glm::radians(100.0F * static_cast<float>(k));
    clip.local(k, 0).rotation = glm::angleAxis(angle, glm::vec3(0, 0, 1)); // crosses 180 degrees
    clip.local(k, 1).rotation = glm::angleAxis(angle, glm::vec3(0, 1, 0));
  }
  clip.local(2, 0).rotation = -clip.local(2, 0).rotation;
  clip.local(3, 1).rotation = -clip.local(3, 1).rotation;
  Clip tipFirst = clip;
  const std::vector<int> tip = {1};
  tipFirst.makeHemisphereContinuous(tip); // the root's track still flips
  ASSERT_TRUE(tipFirst.validate().has_value());
  EXPECT_NE(tipFirst.validate()->find("joint 'root'"), std::string::npos);
  for (int k = 0; k < clip.frameCount(); ++k) {
    EXPECT_EQ(tipFirst.local(k, 0).rotation, clip.local(k, 0).rotation) << "frame " << k;
  }
  const std::vector<int> root = {0, 0}; // a repeat changes nothing
  tipFirst.makeHemisphereContinuous(root);
  clip.makeHemisphereContinuous();
  EXPECT_FALSE(clip.validate().has_value());
  for (size_t i = 0; i < clip.frames.size(); ++i) {
    EXPECT_EQ(tipFirst.frames[i].rotation, clip.frames[i].rotation) << "transform " << i;
  }
}

TEST(Pose, SamplingIntoAFrameEqualsSamplingIntoAVector) {
  Clip clip = twoJointClip();
  clip.local(1, 0).translation = {2.0F, 0.0F, 0.0F};
  clip.local(2, 1).rotation = glm::angleAxis(glm::radians(60.0F), glm::vec3(0, 1, 0));
  std::vector<Transform> expected;
  std::vector<Transform> frame(2);
  for (const double at : {0.0, 0.25, 1.0, 1.5, 2.0, 7.0}) {
    sampleLocalPose(clip, at, expected);
    sampleLocalPose(clip, at, std::span<Transform>(frame));
    for (size_t j = 0; j < frame.size(); ++j) {
      EXPECT_EQ(frame[j].translation, expected[j].translation) << at;
      EXPECT_EQ(frame[j].rotation, expected[j].rotation) << at;
    }
  }
  sampleLocalPose(clip, 1.5, std::span<Transform>(frame));
  const Transform mid = interpolate(clip.local(1, 1), clip.local(2, 1), 0.5F);
  EXPECT_EQ(frame[1].rotation, mid.rotation);
}

} // namespace
} // namespace emotionize
