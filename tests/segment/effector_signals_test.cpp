// Body-space trajectories from tracks of only the joints they read.

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "segment/effector_signals.hpp"
#include "segment/synthetic_body.hpp"

namespace emotionize {
namespace {

// A body that walks forward, turns and swings its right arm, so hips, heading and limb all
// move.
test::SyntheticBody turningBody() {
  test::SyntheticBody body = test::standingBody(30.0, 40);
  Clip& clip = body.clip;
  const int hips = body.mapping.joint(Role::hips);
  const int arm = body.mapping.joint(Role::rightUpperArm);
  for (int k = 0; k < clip.frameCount(); ++k) {
    const auto t = static_cast<float>(k) / 30.0F;
    clip.local(k, hips).translation += glm::vec3(0.1F * t, 0.02F * std::sin(6.0F * t), 1.2F * t);
    clip.local(k, hips).rotation = glm::angleAxis(0.8F * t, glm::vec3(0.0F, 1.0F, 0.0F));
    clip.local(k, arm).rotation = glm::angleAxis(std::sin(4.0F * t), glm::vec3(1.0F, 0.0F, 0.0F));
  }
  return body;
}

TEST(EffectorSignals, BodyTrackFromItsOwnJointsEqualsTheWholeSkeletonTracks) {
  const test::SyntheticBody body = turningBody();
  const int hand = body.mapping.joint(Role::rightHand);
  std::vector<int> all(static_cast<size_t>(body.clip.jointCount()));
  std::iota(all.begin(), all.end(), 0);
  const ModelTracks everything = computeModelTracks(body.clip, all);
  const std::vector<glm::vec3> expected = bodyTrack(everything, body.mapping, hand);
  EXPECT_EQ(bodyTrack(body.clip, body.mapping, hand), expected);
  // Not vacuous: the hand really moves in body space.
  EXPECT_GT(glm::distance(expected.front(), expected[20]), 0.1F);

  const ModelTracks few = computeModelTracks(body.clip, bodyTrackJoints(body.mapping, hand));
  EXPECT_LT(few.joints.size(), body.clip.jointCount());
  EXPECT_EQ(bodyTrack(few, body.mapping, hand), expected);
}

TEST(EffectorSignals, ReadingAnUntrackedJointIsAnError) {
  const test::SyntheticBody body = turningBody();
  const int hand = body.mapping.joint(Role::rightHand);
  const ModelTracks tracks = computeModelTracks(body.clip, bodyTrackJoints(body.mapping, hand));
  EXPECT_THROW((void)tracks.at(0, body.mapping.joint(Role::leftHand)), std::logic_error);
  EXPECT_NO_THROW((void)tracks.at(0, hand));
}

} // namespace
} // namespace emotionize
