#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "emotion/amplitude.hpp"
#include "modify/period_pivot.hpp"
#include "modify/range.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::maxDifference;
using test::onePeriod;
using test::syntheticHumanoid;

// Signed angle (degrees) of a rotation about +X.
float angleAboutX(const glm::quat& q) {
  return glm::degrees(2.0F * std::atan2(q.x, q.w));
}

TEST(Range, FactorOneIsTheIdentity) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  applyRange(clip, h.mapping, h.segmentation, RangeSettings{});
  EXPECT_EQ(maxDifference(clip, h.clip), 0.0);
}

TEST(Range, FactorZeroHoldsThePeriodMeanPose) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  const Segmentation whole = onePeriod(clip);
  RangeSettings settings;
  settings.scale_A = settings.scale_B = settings.scale_C = 0.0;
  applyRange(clip, h.mapping, whole, settings);
  const int arm = h.mapping.joint(Role::rightUpperArm);
  std::vector<glm::quat> samples;
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    samples.push_back(h.clip.local(k, arm).rotation);
  }
  const glm::quat mean = pathWeightedMean(samples).mean;
  for (int k = 0; k < clip.frameCount(); ++k) {
    EXPECT_LT(test::quatDistance(clip.local(k, arm).rotation, mean), 1e-5F) << "frame " << k;
  }
  // Weighted by path, two full cosine cycles average to zero (the first and last frames each
  // weigh half a step, so the repeated end frame does not count twice).
  EXPECT_NEAR(angleAboutX(mean), 0.0F, 1e-3F);
}

TEST(Range, FactorTwoDoublesASwingAboutItsMean) {
  const auto h = syntheticHumanoid(20.0F);
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_B = 2.0;
  applyRange(clip, h.mapping, onePeriod(clip), settings);
  const int arm = h.mapping.joint(Role::rightUpperArm);
  const float mean = 0.0F; // see FactorZeroHoldsThePeriodMeanPose
  for (int k = 0; k < clip.frameCount(); ++k) {
    EXPECT_NEAR(angleAboutX(clip.local(k, arm).rotation),
                mean + 2.0F * (angleAboutX(h.clip.local(k, arm).rotation) - mean), 1e-2F)
        << "frame " << k;
  }
  // Category A (the forearm) was not asked to change.
  const int forearm = h.mapping.joint(Role::rightLowerArm);
  EXPECT_EQ(clip.local(7, forearm).rotation, h.clip.local(7, forearm).rotation);
}

TEST(Range, RoleOverrideBeatsTheCategory) {
  const auto h = syntheticHumanoid(20.0F);
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_B = 2.0;
  settings.role_scale[static_cast<int>(Role::rightUpperArm)] = 0.5;
  applyRange(clip, h.mapping, onePeriod(clip), settings);
  const int arm = h.mapping.joint(Role::rightUpperArm);
  const int leg = h.mapping.joint(Role::leftUpperLeg);
  // The left thigh swings with the right arm: both average 0 degrees over the clip.
  const float armMean = 0.0F;
  EXPECT_NEAR(angleAboutX(clip.local(7, arm).rotation),
              armMean + 0.5F * (angleAboutX(h.clip.local(7, arm).rotation) - armMean), 1e-2F);
  EXPECT_NEAR(angleAboutX(clip.local(7, leg).rotation),
              armMean + 2.0F * (angleAboutX(h.clip.local(7, leg).rotation) - armMean), 1e-2F);
}

TEST(Range, PivotIsThePeriodMeanAwayFromBoundariesAndContinuousAcrossThem) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_B = 0.0;
  applyRange(clip, h.mapping, h.segmentation, settings);
  const int arm = h.mapping.joint(Role::rightUpperArm);
  // Period 1 is frames 15..30; its middle (18..27) holds its mean.
  std::vector<glm::quat> samples;
  for (int k = 15; k <= 30; ++k) {
    samples.push_back(h.clip.local(k, arm).rotation);
  }
  const glm::quat mean = pathWeightedMean(samples).mean;
  for (int k = 19; k <= 26; ++k) {
    EXPECT_LT(test::quatDistance(clip.local(k, arm).rotation, mean), 1e-5F) << "frame " << k;
  }
  // Neighbouring quarter-cycle means differ by ~25 degrees; switching pivots at the boundary
  // would jump by that much. The cross-fade keeps every step within twice the source's
  // largest (4.2 degrees).
  for (int k = 1; k < clip.frameCount(); ++k) {
    EXPECT_LT(angleBetween(clip.local(k, arm).rotation, clip.local(k - 1, arm).rotation),
              glm::radians(8.4F))
        << "frame " << k;
  }
}

// A gesture: raise the arm 60 degrees (frames 0..15), hold it with a 5-degree wiggle, lower it
// (45..60). The hold's mean is 30 degrees from the raise's and the lower's: scaled by 0.7, the
// pivot's travel through the fades alone (0.3 · 30 degrees) would be over three times the
// hold's own swing (2.5 degrees measured).
TEST(Range, EveryPeriodMeasuresTheAskedFactorNextToVeryDifferentMeans) {
  auto h = syntheticHumanoid();
  const int arm = h.mapping.joint(Role::rightUpperArm);
  for (int k = 0; k <= 60; ++k) {
    const float raise = glm::smoothstep(0.0F, 15.0F, static_cast<float>(k)) -
                        glm::smoothstep(45.0F, 60.0F, static_cast<float>(k));
    const float wiggle =
        k > 15 && k < 45 ? 5.0F * std::sin(static_cast<float>(k - 15) * 0.4F) : 0.0F;
    h.clip.local(k, arm).rotation = test::aboutX(60.0F * raise + wiggle);
  }
  Segmentation gesture = h.segmentation;
  gesture.periods = {{0, 15, PeriodCategory::outgoing, 0.0F, 0.0F},
                     {15, 45, PeriodCategory::hold, 0.0F, 0.0F},
                     {45, 60, PeriodCategory::incoming, 0.0F, 0.0F}};
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_B = 0.7;
  applyRange(clip, h.mapping, gesture, settings);
  const auto amplitude = [&](const Clip& c, const Period& p) {
    std::vector<glm::quat> track;
    for (int k = p.start_frame; k <= p.end_frame; ++k) {
      track.push_back(c.local(k, arm).rotation);
    }
    return rotationAmplitudeDeg(track);
  };
  // What the report measures, the mean of the periods' amplitudes, is the asked factor, and so is
  // each of the one-directional periods. The hold keeps part of the pivot's travel between the
  // means (it meets its neighbours halfway, modify/period_pivot.hpp): less swing than the source,
  // more than asked, since a hold next to very different means cannot be stiller than that
  // travel without the jump at its boundaries that PivotTravelsWithTheJoint... below rules out.
  double before = 0.0;
  double after = 0.0;
  for (const Period& p : gesture.periods) {
    before += amplitude(h.clip, p);
    after += amplitude(clip, p);
    const double ratio = amplitude(clip, p) / amplitude(h.clip, p);
    if (p.category == PeriodCategory::hold) {
      EXPECT_GT(ratio, 0.7) << "hold";
      EXPECT_LT(ratio, 0.85) << "hold";
    } else {
      EXPECT_NEAR(ratio, 0.7, 0.7e-2) << "period " << p.start_frame << ".." << p.end_frame;
    }
  }
  EXPECT_NEAR(after / before, 0.7, 0.7e-2);
  float largestStep = 0.0F;
  for (int k = 1; k <= 60; ++k) {
    largestStep = std::max(largestStep, angleBetween(h.clip.local(k, arm).rotation,
                                                     h.clip.local(k - 1, arm).rotation));
  }
  // No step: within twice the source's largest, as for PivotIsThePeriodMean... above.
  for (int k = 1; k <= 60; ++k) {
    EXPECT_LT(angleBetween(clip.local(k, arm).rotation, clip.local(k - 1, arm).rotation),
              2.0F * largestStep)
        << "frame " << k;
  }
}

// A raise (frames 0..15), a perfectly still hold and a lowering (45..60), halved: the pivot's
// travel between the means must go where the arm moves, not into the instant at the boundary
// where it stops.
TEST(Range, PivotTravelsWithTheJointNotAtTheBoundary) {
  auto h = syntheticHumanoid();
  const int arm = h.mapping.joint(Role::rightUpperArm);
  for (int k = 0; k <= 60; ++k) {
    const float raise = glm::smoothstep(0.0F, 15.0F, static_cast<float>(k)) -
                        glm::smoothstep(45.0F, 60.0F, static_cast<float>(k));
    h.clip.local(k, arm).rotation = test::aboutX(60.0F * raise);
  }
  Segmentation gesture = h.segmentation;
  gesture.periods = {{0, 15, PeriodCategory::outgoing, 0.0F, 0.0F},
                     {15, 45, PeriodCategory::hold, 0.0F, 0.0F},
                     {45, 60, PeriodCategory::incoming, 0.0F, 0.0F}};
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_B = 0.5;
  applyRange(clip, h.mapping, gesture, settings);
  const auto step = [&](const Clip& c, int k) {
    return glm::degrees(angleBetween(c.local(k, arm).rotation, c.local(k - 1, arm).rotation));
  };
  // The quality check's measure (quality/motion_quality.hpp): the output's largest step against
  // the source's, after dividing out the output's own overall slow-down (mean over mean).
  double largest[2] = {0.0, 0.0};
  double mean[2] = {0.0, 0.0};
  for (int k = 1; k <= 60; ++k) {
    int i = 0;
    for (const Clip* c : {&h.clip, &clip}) {
      largest[i] = std::max(largest[i], static_cast<double>(step(*c, k)));
      mean[i++] += step(*c, k) / 60.0;
    }
  }
  const double relativePeak = largest[1] / (largest[0] * mean[1] / mean[0]);
  // A fade over a tenth of each period: 4.6 (16.7 degrees in one frame). Travelling with the
  // joint: 2.2, the peak late in the raise; a perfectly still hold is the hardest case (real holds
  // move, and their progress then takes a share of the travel).
  EXPECT_LT(relativePeak, 2.5);
}

TEST(Range, BounceScalesHipsHeightAboutItsPeriodMean) {
  const auto h = syntheticHumanoid();
  Clip clip = h.clip;
  RangeSettings settings;
  settings.bounce_scale = 2.0;
  const Segmentation whole = onePeriod(clip);
  applyRange(clip, h.mapping, whole, settings);
  const int hips = h.mapping.joint(Role::hips);
  std::vector<double> height;
  for (int k = 0; k < clip.frameCount(); ++k) {
    height.push_back(h.clip.local(k, hips).translation.y);
  }
  const double mean = pathWeightedMean(height).mean;
  for (int k = 0; k < clip.frameCount(); ++k) {
    const double before = h.clip.local(k, hips).translation.y - mean;
    EXPECT_NEAR(clip.local(k, hips).translation.y - mean, 2.0 * before, 1e-5) << "frame " << k;
    EXPECT_EQ(clip.local(k, hips).translation.x, h.clip.local(k, hips).translation.x);
  }
}

TEST(Range, LoopStaysALoopAndOutputIsValid) {
  const auto h = syntheticHumanoid();
  ASSERT_TRUE(h.segmentation.loops);
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_A = 1.7;
  settings.scale_B = 0.3;
  settings.bounce_scale = 0.0;
  applyRange(clip, h.mapping, h.segmentation, settings);
  const int last = clip.frameCount() - 1;
  for (int j = 0; j < clip.jointCount(); ++j) {
    EXPECT_LT(test::quatDistance(clip.local(0, j).rotation, clip.local(last, j).rotation), 1e-5F);
    EXPECT_NEAR(clip.local(0, j).translation.y, clip.local(last, j).translation.y, 1e-5F);
  }
  EXPECT_FALSE(clip.validate().has_value()) << *clip.validate();
  EXPECT_EQ(clip.skeleton.names, h.clip.skeleton.names);
}

TEST(PeriodPivot, BlendsSymmetricallyAtBoundaries) {
  const std::vector<Period> periods = {{0, 10}, {10, 20}};
  const std::vector<PivotBlend> blend = periodPivotBlend(periods, 21, false, {1.0, 1.0}, 0.1);
  EXPECT_EQ(blend[5].period_a, 0);
  EXPECT_EQ(blend[5].weight, 0.0F);
  EXPECT_EQ(blend[10].period_a, 0);
  EXPECT_EQ(blend[10].period_b, 1);
  EXPECT_FLOAT_EQ(blend[10].weight, 0.5F);
  EXPECT_EQ(blend[15].period_a, 1);
  EXPECT_EQ(blend[15].period_b, 1);
}

// The range pivot's progress is the track's path plus a quarter of its mean step per frame.
// Period 0 moves 1 per frame over frames 0..10, period 1 half as fast over 10..30: their centres
// lie at half their progress (frames 5 and 20), and the weight is 1/2 at the boundary.
TEST(PeriodPivot, PathPivotFollowsTheTracksProgressAndIsHalfwayAtTheBoundary) {
  const std::vector<Period> periods = {{0, 10}, {10, 30}};
  std::vector<double> steps(30, 0.5);
  for (int k = 0; k < 10; ++k) {
    steps[k] = 1.0;
  }
  const std::vector<PivotBlend> blend = pathPivotBlend(periods, steps, false);
  ASSERT_EQ(blend.size(), 31U);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(blend[k].period_a, 0) << "frame " << k;
    EXPECT_EQ(blend[k].weight, 0.0F) << "frame " << k;
  }
  EXPECT_LT(blend[5].weight, 1e-6F); // the centre, up to rounding of the progress sums
  EXPECT_EQ(blend[10].period_a, 0);
  EXPECT_EQ(blend[10].period_b, 1);
  EXPECT_NEAR(blend[10].weight, 0.5F, 1e-6F);
  for (int k = 5; k < 19; ++k) {
    EXPECT_GT(blend[k + 1].weight, blend[k].weight) << "frame " << k;
  }
  for (int k = 21; k <= 30; ++k) {
    EXPECT_EQ(blend[k].period_a, 1) << "frame " << k;
    EXPECT_EQ(blend[k].weight, 0.0F) << "frame " << k;
  }
}

// A still period 1: nearly all the progress between the centres lies in period 0 (share 0.87
// at the boundary), so the bend reaches its bound 2 and the weight at the boundary is
// smoothstep(0.87^2) = 0.84; the still period's frames take the rest, creeping evenly in time.
TEST(PeriodPivot, PathPivotBendIsBoundedNextToAStillPeriod) {
  const std::vector<Period> periods = {{0, 10}, {10, 30}};
  std::vector<double> steps(30, 0.0);
  for (int k = 0; k < 10; ++k) {
    steps[k] = 1.0;
  }
  const std::vector<PivotBlend> blend = pathPivotBlend(periods, steps, false);
  const double time = 0.25 * 10.0 / 30.0;
  const double share = (5.0 + 5.0 * time) / (5.0 + 15.0 * time);
  const double bent = share * share;
  EXPECT_NEAR(blend[10].weight, bent * bent * (3.0 - 2.0 * bent), 1e-5);
  for (int k = 10; k < 19; ++k) {
    EXPECT_GT(blend[k + 1].weight, blend[k].weight) << "frame " << k;
    EXPECT_LT(blend[k + 1].weight - blend[k].weight, 0.05F) << "frame " << k;
  }
}

TEST(Range, OnlyScaledJointsChangeAndLargeSwingsStayContinuous) {
  const auto h = syntheticHumanoid(85.0F); // doubled to 170 degrees about the mean
  Clip clip = h.clip;
  RangeSettings settings;
  settings.scale_A = 2.0;
  settings.scale_B = 2.0;
  settings.scale_C = 2.0;
  applyRange(clip, h.mapping, h.segmentation, settings);
  ASSERT_FALSE(clip.validate().has_value()) << *clip.validate();
  Clip realigned = clip;
  realigned.makeHemisphereContinuous();
  EXPECT_EQ(maxDifference(realigned, clip), 0.0);
  const int unmapped = clip.skeleton.find("headTop");
  for (int k = 0; k < clip.frameCount(); ++k) {
    ASSERT_EQ(clip.local(k, unmapped).rotation, h.clip.local(k, unmapped).rotation);
  }
}

TEST(PeriodPivot, LeansIntoThePeriodThatSwingsMore) {
  const std::vector<Period> periods = {{0, 35}, {35, 80}};
  // Period 0 still: shift s = 1/2, half-width 0.1 · min(35 / 0.5, 45 / 1.5) = 3 frames, centred
  // at 36.5: the fade reaches 1.5 frames into period 0 and 4.5 (its 10%) into period 1.
  const std::vector<PivotBlend> blend = periodPivotBlend(periods, 81, false, {0.0, 5.0}, 0.1);
  EXPECT_EQ(blend[33].period_b, 0);
  EXPECT_EQ(blend[34].period_b, 1);
  EXPECT_LT(blend[35].weight, 0.25F);
  EXPECT_GT(blend[39].weight, 0.9F);
  EXPECT_EQ(blend[40].period_a, 1);
  EXPECT_EQ(blend[40].period_b, 1);
  // Period 1 still: half-width 0.1 · 35 / 1.5, centred at 33.83, 3.5 frames into period 0.
  const std::vector<PivotBlend> mirrored = periodPivotBlend(periods, 81, false, {5.0, 0.0}, 0.1);
  EXPECT_EQ(mirrored[31].period_b, 0);
  EXPECT_EQ(mirrored[32].period_b, 1);
  EXPECT_GT(mirrored[35].weight, 0.75F);
  EXPECT_EQ(mirrored[36].period_b, 1);
  EXPECT_EQ(mirrored[37].period_a, 1);
}

} // namespace
} // namespace emotionize
