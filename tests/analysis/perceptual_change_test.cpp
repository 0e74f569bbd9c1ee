// The perceptual measure: the same motion at another frame rate or in other units measures the
// same; a known modifier change shows up in its feature with the right sign and size; the
// judge labels and projects as defined.

#include <cmath>

#include <gtest/gtest.h>

#include "analysis/judge.hpp"
#include "analysis/perceptual_change.hpp"
#include "analysis/take.hpp"
#include "core/pose.hpp"
#include "mapping/joint_mapper.hpp"
#include "modify/chain.hpp"
#include "support/sample_take.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

FeatureVector describe(const Clip& clip) {
  Result<HumanoidMapping> mapping = mapHumanoid(clip, MappingOverrides{});
  EXPECT_TRUE(mapping.ok());
  return describeMotion(clip, *mapping);
}

// The clip sampled `factor` times as densely (interpolated between its frames).
Clip resampled(const Clip& clip, int factor) {
  Clip out = clip;
  out.fps = clip.fps * factor;
  out.resizeFrames((clip.frameCount() - 1) * factor + 1);
  std::vector<Transform> pose;
  for (int k = 0; k < out.frameCount(); ++k) {
    sampleLocalPose(clip, static_cast<double>(k) / factor, pose);
    std::copy(pose.begin(), pose.end(), out.frames.begin() + k * out.jointCount());
  }
  out.makeHemisphereContinuous();
  return out;
}

// The clip in centimetres.
Clip inCentimetres(const Clip& clip) {
  Clip out = clip;
  for (Transform& t : out.skeleton.rest) {
    t.translation *= 100.0F;
  }
  for (Transform& t : out.frames) {
    t.translation *= 100.0F;
  }
  return out;
}

void expectSameMotion(const FeatureVector& a, const FeatureVector& b, double logTolerance) {
  for (const FeatureInfo& info : featureTable()) {
    const auto f = static_cast<size_t>(info.feature);
    const double tolerance = info.unit == "log ratio" ? logTolerance
                             : info.unit == "degrees" ? 0.5
                                                      : 0.005;
    EXPECT_NEAR(a[f], b[f], tolerance) << info.name;
  }
}

TEST(PerceptualChange, TheSameMotionAtFourTimesTheFrameRateMeasuresTheSame) {
  const Take walk = test::sampleWalkTake();
  const Clip& clip = walk.prepared.clip();
  // Interpolation smooths the path a little; the 30 Hz grid keeps the effector shape close.
  expectSameMotion(describe(clip), describe(resampled(clip, 4)), 0.1);
}

TEST(PerceptualChange, TheSameMotionInCentimetresMeasuresTheSame) {
  const Take walk = test::sampleWalkTake();
  expectSameMotion(describe(walk.prepared.clip()), describe(inCentimetres(walk.prepared.clip())),
                   1e-3);
}

TEST(PerceptualChange, AClipComparedWithItselfHasNoChange) {
  const Take walk = test::sampleWalkTake();
  const FeatureVector d = describeMotion(walk.prepared.clip(), walk.prepared.mapping());
  for (const double v : perceptualChange(d, d)) {
    EXPECT_EQ(v, 0.0);
  }
}

FeatureVector changeMadeBy(const Take& take, const EmotionProfile& profile) {
  Result<EmotionResult> out = applyEmotion(take.prepared, profile, ChainOptions{});
  EXPECT_TRUE(out.ok());
  return perceptualChange(describeMotion(take.prepared.clip(), take.prepared.mapping()),
                          describeMotion(out->clip, take.prepared.mapping()));
}

double at(const FeatureVector& v, Feature f) {
  return v[static_cast<size_t>(f)];
}

TEST(PerceptualChange, ASlowerTempoLowersTheTempoFeatureByItsLogRatio) {
  const Take walk = test::sampleWalkTake();
  EmotionProfile slow;
  slow.speed.tempo_factor = 0.7;
  const FeatureVector change = changeMadeBy(walk, slow);
  EXPECT_NEAR(at(change, Feature::tempo), std::log(0.7), 0.05);
  EXPECT_NEAR(at(change, Feature::range_B), 0.0, 0.05); // a time warp keeps the poses
  EXPECT_NEAR(at(change, Feature::head_pitch), 0.0, 0.5);
}

TEST(PerceptualChange, PostureAndRangeShowInTheirFeatures) {
  const Take walk = test::sampleWalkTake();
  EmotionProfile bent;
  bent.posture[PostureGroup::head].pitch_deg = 12.0;
  bent.posture[PostureGroup::spine].pitch_deg = 8.0;
  bent.posture[PostureGroup::shoulders].roll_deg = 10.0;
  bent.range.scale_B = 0.5;
  const FeatureVector change = changeMadeBy(walk, bent);
  EXPECT_GT(at(change, Feature::head_pitch), 12.0); // the spine carries the head too
  EXPECT_GT(at(change, Feature::trunk_flexion), 4.0);
  EXPECT_GT(at(change, Feature::shoulder_height), 0.005); // lifted shoulders sit higher
  EXPECT_LT(at(change, Feature::range_B), std::log(0.7));
}

TEST(PerceptualChange, ScalesAreAtLeastTheViewerThresholds) {
  for (const FeatureInfo& info : featureTable()) {
    EXPECT_GE(featureScale(info.feature), info.viewer_threshold) << info.name;
    EXPECT_GT(info.viewer_threshold, 0.0) << info.name;
  }
  FeatureVector change{};
  change[static_cast<size_t>(Feature::head_pitch)] = featureScale(Feature::head_pitch);
  EXPECT_DOUBLE_EQ(scaleChange(change)[static_cast<size_t>(Feature::head_pitch)], 1.0);
}

FeatureVector along(Feature f, double value) {
  FeatureVector v{};
  v[static_cast<size_t>(f)] = value;
  return v;
}

TEST(Judge, LabelsByTheNearestCentroidWithNeutralAtTheOrigin) {
  const Judge judge = Judge::fromChanges({{"sad", along(Feature::tempo, -2.0)},
                                          {"sad", along(Feature::tempo, -4.0)},
                                          {"angry", along(Feature::tempo, 3.0)}});
  ASSERT_EQ(judge.centroids.size(), 2U);
  EXPECT_DOUBLE_EQ(judge.centroids[0].scaled[0], -3.0); // the mean of its changes
  EXPECT_EQ(judge.label(along(Feature::tempo, -2.0), true), "sad");
  EXPECT_EQ(judge.label(along(Feature::tempo, -1.0), true), "neutral");
  EXPECT_EQ(judge.label(along(Feature::tempo, -1.0), false), "sad"); // 3-way: no neutral
  EXPECT_EQ(judge.label(along(Feature::tempo, 2.0), true), "angry");
}

TEST(Judge, StrengthIsTheProjectionOnTheCentroidOverItsSquaredLength) {
  const Judge judge = Judge::fromChanges({{"sad", along(Feature::tempo, -2.0)}});
  EXPECT_DOUBLE_EQ(judge.strength(along(Feature::tempo, -2.0), "sad"), 1.0);
  EXPECT_DOUBLE_EQ(judge.strength(along(Feature::tempo, -1.0), "sad"), 0.5);
  EXPECT_DOUBLE_EQ(judge.strength(along(Feature::tempo, 1.0), "sad"), -0.5);
  EXPECT_DOUBLE_EQ(judge.strength(along(Feature::head_pitch, 5.0), "sad"), 0.0); // orthogonal
  EXPECT_TRUE(std::isnan(judge.strength(along(Feature::tempo, 1.0), "happy")));
}

} // namespace
} // namespace emotionize
