#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/pose.hpp"
#include "modify/speed.hpp"
#include "modify/synthetic_humanoid.hpp"
#include "modify/warp_pace.hpp"
#include "segment/effector_signals.hpp"

namespace emotionize {
namespace {

using test::maxDifference;
using test::syntheticHumanoid;

void expectMonotone(const TimeWarp& warp, int sourceFrames) {
  ASSERT_FALSE(warp.source_frame.empty());
  EXPECT_EQ(warp.source_frame.front(), 0.0);
  EXPECT_EQ(warp.source_frame.back(), sourceFrames - 1);
  for (size_t i = 1; i < warp.source_frame.size(); ++i) {
    EXPECT_GE(warp.source_frame[i], warp.source_frame[i - 1]) << "output frame " << i;
  }
}

TEST(Speed, IdentityWarpReturnsTheInput) {
  const auto h = syntheticHumanoid();
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, {}, h.clip.fps);
  ASSERT_EQ(warp.outputFrameCount(), h.clip.frameCount());
  for (int i = 0; i < warp.outputFrameCount(); ++i) {
    EXPECT_EQ(warp.source_frame[i], i);
  }
  EXPECT_EQ(maxDifference(resampleClip(h.clip, warp), h.clip), 0.0);
}

TEST(Speed, TempoTwoHalvesTheDuration) {
  const auto h = syntheticHumanoid();
  SpeedSettings settings;
  settings.tempo_factor = 2.0;
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, settings, h.clip.fps);
  expectMonotone(warp, h.clip.frameCount());
  const Clip out = resampleClip(h.clip, warp);
  EXPECT_EQ(out.frameCount(), 31);
  EXPECT_DOUBLE_EQ(out.duration(), h.clip.duration() / 2.0);
  // Output frame i shows source frame 2i.
  for (int i = 0; i < out.frameCount(); ++i) {
    EXPECT_NEAR(warp.source_frame[i], 2.0 * i, 1e-9);
  }
  EXPECT_EQ(out.skeleton.names, h.clip.skeleton.names);
  EXPECT_FALSE(out.validate().has_value());
}

TEST(Speed, CategoryFactorChangesOnlyItsPeriods) {
  // Periods of 15 frames (0.5 s), alternately outgoing and incoming.
  const auto h = syntheticHumanoid();
  SpeedSettings settings;
  settings.outgoing_factor = 0.5; // outgoing periods last 1 s instead of 0.5 s
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, settings, h.clip.fps);
  expectMonotone(warp, h.clip.frameCount());
  EXPECT_EQ(warp.outputFrameCount(), 2 * 30 + 2 * 15 + 1);
  EXPECT_NEAR(outputFrameOf(warp, 15), 30.0, 1e-9);
  EXPECT_NEAR(outputFrameOf(warp, 30), 45.0, 1e-9);
  const Segmentation moved = warpSegmentation(h.segmentation, warp);
  EXPECT_EQ(moved.periods[1].start_frame, 30);
  EXPECT_EQ(moved.periods[1].end_frame, 45);
  EXPECT_EQ(moved.periods.back().end_frame, warp.outputFrameCount() - 1);
}

// Coefficient of variation of the main effector's speed (body space) over the clip.
double speedVariation(const Clip& clip, const HumanoidMapping& mapping) {
  const auto path = bodyTrack(clip, mapping, mapping.joint(Role::rightHand));
  std::vector<double> speed;
  for (size_t k = 1; k < path.size(); ++k) {
    speed.push_back(glm::distance(path[k], path[k - 1]));
  }
  double mean = 0.0;
  for (const double v : speed) {
    mean += v;
  }
  mean /= static_cast<double>(speed.size());
  double variance = 0.0;
  for (const double v : speed) {
    variance += (v - mean) * (v - mean);
  }
  return std::sqrt(variance / static_cast<double>(speed.size())) / mean;
}

TEST(Speed, SustainedEvensTheVelocityAndSuddenSharpensIt) {
  const auto h = syntheticHumanoid(30.0F);
  const double captured = speedVariation(h.clip, h.mapping);
  SpeedSettings sustained;
  sustained.acceleration_sharpness = -1.0;
  SpeedSettings sudden;
  sudden.acceleration_sharpness = 1.0;
  const TimeWarp even = buildTimeWarp(h.clip, h.mapping, h.segmentation, sustained, 30.0);
  const TimeWarp sharp = buildTimeWarp(h.clip, h.mapping, h.segmentation, sudden, 30.0);
  expectMonotone(even, h.clip.frameCount());
  expectMonotone(sharp, h.clip.frameCount());
  // Shaping redistributes time inside periods; each period keeps its duration.
  EXPECT_EQ(even.outputFrameCount(), h.clip.frameCount());
  EXPECT_NEAR(outputFrameOf(even, 15), 15.0, 1e-6);
  // The shaping is bounded (modify/warp_pace.hpp): on this swing, whose speed falls to zero
  // at every boundary, it takes out over a quarter of the variation (the rate's step limit
  // shaves the rush where the hand stops: 28% where it took out 31% without it) or adds two
  // fifths.
  EXPECT_LT(speedVariation(resampleClip(h.clip, even), h.mapping), 0.75 * captured);
  EXPECT_GT(speedVariation(resampleClip(h.clip, sharp), h.mapping), 1.3 * captured);
}

// Source frames per output frame, one per step between output frames.
std::vector<double> rates(const TimeWarp& warp) {
  std::vector<double> out;
  for (size_t i = 1; i < warp.source_frame.size(); ++i) {
    out.push_back(warp.source_frame[i] - warp.source_frame[i - 1]);
  }
  return out;
}

double largestLogRateStep(const TimeWarp& warp) {
  const std::vector<double> r = rates(warp);
  double worst = 0.0;
  for (size_t i = 1; i < r.size(); ++i) {
    worst = std::max(worst, std::abs(std::log(r[i] / r[i - 1])));
  }
  return worst;
}

TEST(Speed, RateIsContinuousAcrossAPeriodStep) {
  // Outgoing periods at half the rate of incoming ones: a step of x2 in the rate, which the
  // warp used to take in one frame (a log step of ln 2 = 0.69).
  const auto h = syntheticHumanoid();
  SpeedSettings settings;
  settings.outgoing_factor = 0.5;
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, settings, h.clip.fps);
  expectMonotone(warp, h.clip.frameCount());
  // The fade spans a quarter of each 15-frame period on either side of the boundary: the
  // smoothstep's steepest slope is 1.5 ln 2 / 7.5 = 0.14 per source frame, and an output frame
  // covers at most one source frame.
  EXPECT_LT(largestLogRateStep(warp), 0.15);
  // Every rate stays near the range of the two periods' mean rates (0.5 and 1 source frames per
  // output frame): the fades' share of the neighbour's rate is paid back inside the period.
  for (const double r : rates(warp)) {
    EXPECT_GT(r, 0.5 / 1.1);
    EXPECT_LT(r, 1.0 * 1.1);
  }
  // Each period still lasts what it was asked to.
  EXPECT_EQ(warp.outputFrameCount(), 2 * 30 + 2 * 15 + 1);
  EXPECT_NEAR(outputFrameOf(warp, 15), 30.0, 1e-6);
  EXPECT_NEAR(outputFrameOf(warp, 30), 45.0, 1e-6);
  EXPECT_NEAR(outputFrameOf(warp, 45), 75.0, 1e-6);
}

TEST(Speed, RateChangesBoundedlyAroundAShortPeriod) {
  // A 3-frame outgoing period (a run's quick push-off) at half the rate of its 27-frame
  // neighbours, shaped as sad: the fades there are a frame wide, and the rate used to change by
  // 0.3 source frames per output frame in one frame.
  auto h = syntheticHumanoid();
  h.segmentation.periods = {{0, 3, PeriodCategory::outgoing, 0.0F, 0.0F},
                            {3, 30, PeriodCategory::incoming, 0.0F, 0.0F},
                            {30, 33, PeriodCategory::outgoing, 0.0F, 0.0F},
                            {33, 60, PeriodCategory::incoming, 0.0F, 0.0F}};
  SpeedSettings settings;
  settings.outgoing_factor = 0.5;
  settings.acceleration_sharpness = -1.0;
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, settings, h.clip.fps);
  expectMonotone(warp, h.clip.frameCount());
  // Source frames per output frame at equal fps are source seconds per output second.
  const std::vector<double> r = rates(warp);
  double worst = 0.0;
  for (size_t i = 1; i < r.size(); ++i) {
    worst = std::max(worst, std::abs(r[i] - r[i - 1]));
  }
  EXPECT_LE(worst, 1.05 * kMaxRateChange / h.clip.fps);
  // The long periods keep their 27 frames; the short ones (asked: 6 output frames each) are
  // slowed down only as far as the limit lets them, so the clip is up to 5% short of 66.
  EXPECT_NEAR(outputFrameOf(warp, 30) - outputFrameOf(warp, 3), 27.0, 1.0);
  EXPECT_NEAR(outputFrameOf(warp, 60) - outputFrameOf(warp, 33), 27.0, 1.0);
  EXPECT_GE(warp.outputFrameCount() - 1, 0.95 * 66.0);
}

TEST(Speed, SustainedShapingDoesNotFastForwardANearStop) {
  // One period in which the hand nearly stops half-way while the hips walk on at a steady
  // 1.2 m/s: sad's evening-out used to give the stop almost no output time, so the whole body
  // (hips included) rushed through it at up to 10x.
  auto h = syntheticHumanoid();
  const int hips = h.mapping.joint(Role::hips);
  const int arm = h.mapping.joint(Role::rightUpperArm);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    const double x = k / 60.0; // 0..1 over the clip
    // Angle along a smooth curve whose speed dips to 2% of its mean at x = 0.5.
    const double angle =
        60.0 * (x + 0.98 * std::sin(2.0 * 3.14159265358979 * x) / (2.0 * 3.14159265358979));
    h.clip.local(k, arm).rotation = test::aboutX(static_cast<float>(angle));
    h.clip.local(k, hips).translation.z = static_cast<float>(1.2 * k / h.clip.fps);
  }
  h.segmentation = test::onePeriod(h.clip);
  SpeedSettings sad;
  sad.tempo_factor = 0.8;
  sad.acceleration_sharpness = -1.0;
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, sad, h.clip.fps);
  expectMonotone(warp, h.clip.frameCount());
  const Clip out = resampleClip(h.clip, warp);
  // The hips' peak speed over their mean speed, against the source's (1: steady).
  double peak = 0.0;
  for (int k = 1; k < out.frameCount(); ++k) {
    peak = std::max(peak, static_cast<double>(out.local(k, hips).translation.z -
                                              out.local(k - 1, hips).translation.z));
  }
  const double mean = static_cast<double>(out.local(out.frameCount() - 1, hips).translation.z) /
                      (out.frameCount() - 1);
  EXPECT_LE(peak / mean, 1.5);
  EXPECT_GT(peak / mean, 1.1); // the stop is still shortened: sad evens the hand out
  EXPECT_NEAR(out.duration(), h.clip.duration() / 0.8, 1.0 / out.fps);
}

TEST(Speed, OutputFpsResamplesFromTheSourceAndKeepsLoops) {
  const auto h = syntheticHumanoid();
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, {}, 60.0);
  const Clip out = resampleClip(h.clip, warp);
  EXPECT_EQ(out.frameCount(), 121);
  EXPECT_EQ(out.fps, 60.0);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    for (int j = 0; j < out.jointCount(); ++j) {
      EXPECT_LT(test::quatDistance(out.local(2 * k, j).rotation, h.clip.local(k, j).rotation),
                1e-6F);
    }
  }
  const int last = out.frameCount() - 1;
  for (int j = 0; j < out.jointCount(); ++j) {
    EXPECT_LT(test::quatDistance(out.local(0, j).rotation, out.local(last, j).rotation), 1e-5F);
  }
}

TEST(Speed, RootMotionFollowsTheWarp) {
  auto h = syntheticHumanoid();
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    h.clip.local(k, hips).translation.z = 0.05F * static_cast<float>(k); // walking forward
  }
  SpeedSettings slow;
  slow.tempo_factor = 0.5;
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, slow, 30.0);
  const Clip out = resampleClip(h.clip, warp);
  EXPECT_EQ(out.frameCount(), 121);
  // Same ground covered, in twice the time.
  EXPECT_NEAR(out.local(120, hips).translation.z, 3.0F, 1e-5F);
  EXPECT_NEAR(out.local(60, hips).translation.z, 1.5F, 1e-5F);
}

TEST(Speed, ALoopRunsAtTheSameRateAtBothEnds) {
  // The synthetic swing is a loop (Segmentation::loops); its first period is outgoing, its last
  // incoming, so without the wrap their different factors and the shaping would meet at the
  // seam with different rates (a hitch every time the cycle repeats).
  const auto h = syntheticHumanoid();
  SpeedSettings settings;
  settings.outgoing_factor = 0.7;
  settings.acceleration_sharpness = -0.8;
  const TimeWarp warp = buildTimeWarp(h.clip, h.mapping, h.segmentation, settings, h.clip.fps);
  expectMonotone(warp, h.clip.frameCount());
  // The last step and the first are neighbours across the seam: they differ no more than any
  // two neighbouring steps inside the clip.
  const std::vector<double> r = rates(warp);
  EXPECT_LE(std::abs(std::log(r.front() / r.back())), 1.1 * largestLogRateStep(warp));
  EXPECT_LT(largestLogRateStep(warp), 0.2);
}

} // namespace
} // namespace emotionize
