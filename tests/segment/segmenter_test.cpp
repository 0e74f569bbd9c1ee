// Periods of synthetic clips whose answer is known analytically.

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "segment/segmenter.hpp"
#include "segment/synthetic_body.hpp"

namespace emotionize {
namespace {

using test::kPi;
using test::standingBody;
using test::SyntheticBody;

// Periods start at 0, end at the last frame and share their boundaries.
void expectTiling(const Segmentation& s, const Clip& clip) {
  ASSERT_FALSE(s.periods.empty());
  EXPECT_EQ(s.periods.front().start_frame, 0);
  EXPECT_EQ(s.periods.back().end_frame, clip.frameCount() - 1);
  for (size_t i = 0; i + 1 < s.periods.size(); ++i) {
    EXPECT_EQ(s.periods[i].end_frame, s.periods[i + 1].start_frame);
    EXPECT_LT(s.periods[i].start_frame, s.periods[i].end_frame);
  }
}

int rightUpperArm(const SyntheticBody& body) {
  return body.mapping.joint(Role::rightUpperArm);
}

TEST(Segmenter, SwingingArmHasBoundariesAtTheAnalyticReversals) {
  // theta(t) = 0.6 sin(2 pi t / T) - 0.3: reversals where the cosine vanishes,
  // t = T/4 + n T/2 = 0.3, 0.9, ..., 3.9 s, i.e. frames 9, 27, ..., 117 at 30 fps. 117 is
  // closer to the clip's end (frame 120) than the minimum period, so it merges into the last.
  SyntheticBody body = standingBody(30.0, 121);
  const double period_s = 1.2;
  test::animateAboutX(body.clip, rightUpperArm(body),
                      [&](double t) { return 0.6 * std::sin(2.0 * kPi * t / period_s) - 0.3; });
  const Segmentation s = segmentClip(body.clip, body.mapping, {});
  EXPECT_EQ(s.main_effector, Role::rightHand);
  expectTiling(s, body.clip);
  const std::vector<int> expected = {9, 27, 45, 63, 81, 99};
  ASSERT_EQ(s.periods.size(), expected.size() + 1);
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(s.periods[i].end_frame, expected[i], 1) << "boundary " << i;
  }
  // Forward swings (theta decreasing to -0.9) raise the hand away from the body centre, back
  // swings (to 0.3) bring it nearer. (The first period, -0.3 to 0.3, ends as far from the centre
  // as it starts, so its category says nothing.)
  for (size_t i = 1; i < expected.size(); ++i) {
    const PeriodCategory want = i % 2 == 1 ? PeriodCategory::outgoing : PeriodCategory::incoming;
    EXPECT_EQ(s.periods[i].category, want) << "period " << i;
    EXPECT_GT(s.periods[i].peak_speed_mps, 0.5F);
  }
}

TEST(Segmenter, ReachAndReturnIsOutgoingThenIncoming) {
  // The arm rises forward to nearly horizontal over 1 s and comes back over 1 s.
  SyntheticBody body = standingBody(30.0, 61);
  test::animateAboutX(body.clip, rightUpperArm(body),
                      [](double t) { return -0.7 * (1.0 - std::cos(kPi * t)); });
  const Segmentation s = segmentClip(body.clip, body.mapping, {});
  expectTiling(s, body.clip);
  ASSERT_EQ(s.periods.size(), 2U);
  EXPECT_NEAR(s.periods[0].end_frame, 30, 1);
  EXPECT_EQ(s.periods[0].category, PeriodCategory::outgoing);
  EXPECT_EQ(s.periods[1].category, PeriodCategory::incoming);
  // The hand (0.55 m from the shoulder) sweeps 1.4 rad each way: 0.77 m of arc.
  EXPECT_NEAR(s.periods[0].path_length_m, 0.77F, 0.03F);
  EXPECT_NEAR(s.periods[1].path_length_m, 0.77F, 0.03F);
}

TEST(Segmenter, ReachHoldReturnHasAHoldInTheMiddle) {
  // Reach during [0, 1] s, hold still during [1, 2] s, return during [2, 3] s.
  SyntheticBody body = standingBody(30.0, 91);
  test::animateAboutX(body.clip, rightUpperArm(body), [](double t) {
    const double phase = t < 1.0 ? t : (t < 2.0 ? 1.0 : 3.0 - t);
    return -0.7 * (1.0 - std::cos(kPi * phase));
  });
  const Segmentation s = segmentClip(body.clip, body.mapping, {});
  expectTiling(s, body.clip);
  ASSERT_EQ(s.periods.size(), 3U);
  EXPECT_EQ(s.periods[0].category, PeriodCategory::outgoing);
  EXPECT_EQ(s.periods[1].category, PeriodCategory::hold);
  EXPECT_EQ(s.periods[2].category, PeriodCategory::incoming);
  EXPECT_NEAR(s.periods[1].start_frame, 30, 1);
  EXPECT_NEAR(s.periods[1].end_frame, 60, 1);
}

TEST(Segmenter, NoisyStillClipIsOneHold) {
  // Every joint jitters by up to 0.5 degrees and the hips by up to 2 mm, independently per
  // frame (a fixed seed; mt19937's raw output is fixed by the standard).
  SyntheticBody body = standingBody(30.0, 150);
  std::mt19937 random(7);
  const auto unit = [&]() { return static_cast<float>(random()) / 4294967296.0F * 2.0F - 1.0F; };
  const float max_angle = 0.5F * static_cast<float>(kPi) / 180.0F;
  for (int k = 0; k < body.clip.frameCount(); ++k) {
    for (int j = 0; j < body.clip.jointCount(); ++j) {
      Transform& t = body.clip.local(k, j);
      const glm::vec3 axis = glm::normalize(glm::vec3(unit(), unit(), unit()) + 1e-3F);
      t.rotation = glm::angleAxis(max_angle * unit(), axis);
    }
    body.clip.local(k, 0).translation += 0.002F * glm::vec3(unit(), unit(), unit());
  }
  body.clip.makeHemisphereContinuous();
  const Segmentation s = segmentClip(body.clip, body.mapping, {});
  ASSERT_EQ(s.periods.size(), 1U);
  EXPECT_EQ(s.periods[0].category, PeriodCategory::hold);
  expectTiling(s, body.clip);
  EXPECT_TRUE(s.contacts.size() == 2U) << "both feet stand the whole time";
}

TEST(Segmenter, SingleFrameClipIsOnePeriod) {
  const SyntheticBody body = standingBody(30.0, 1);
  const Segmentation s = segmentClip(body.clip, body.mapping, {});
  ASSERT_EQ(s.periods.size(), 1U);
  EXPECT_EQ(s.periods[0].start_frame, 0);
  EXPECT_EQ(s.periods[0].end_frame, 0);
}

TEST(Segmenter, OverridesReplaceEffectorAndBoundaries) {
  SyntheticBody body = standingBody(30.0, 61);
  test::animateAboutX(body.clip, rightUpperArm(body),
                      [](double t) { return -0.7 * (1.0 - std::cos(kPi * t)); });
  SegmentOptions options;
  options.main_effector = Role::leftHand;
  options.boundaries_s = {1.5, 0.5, 0.5, -1.0, 99.0}; // unsorted, repeated, outside the clip
  const Segmentation s = segmentClip(body.clip, body.mapping, options);
  EXPECT_EQ(s.main_effector, Role::leftHand);
  EXPECT_EQ(s.main_effector_joint, body.clip.skeleton.find("Hand_L"));
  ASSERT_EQ(s.periods.size(), 3U);
  EXPECT_EQ(s.periods[0].end_frame, 15);
  EXPECT_EQ(s.periods[1].end_frame, 45);
  // The left hand does not move: every period is a hold.
  for (const Period& p : s.periods) {
    EXPECT_EQ(p.category, PeriodCategory::hold);
  }
}

TEST(Segmenter, UnmappedOverrideFallsBackToTheAutomaticChoice) {
  SyntheticBody body = standingBody(30.0, 61);
  test::animateAboutX(body.clip, rightUpperArm(body),
                      [](double t) { return -0.7 * (1.0 - std::cos(kPi * t)); });
  SegmentOptions options;
  options.main_effector = Role::leftToes; // not in the synthetic rig
  const Segmentation s = segmentClip(body.clip, body.mapping, options);
  EXPECT_EQ(s.main_effector, Role::rightHand);
}

} // namespace
} // namespace emotionize
