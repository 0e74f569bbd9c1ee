#include <gtest/gtest.h>

#include <cmath>

#include "emotion/library.hpp"
#include "emotion/prepared_clip.hpp"
#include "modify/chain.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::maxDifference;
using test::syntheticHumanoid;

EmotionProfile strongProfile() {
  EmotionProfile p;
  p.name = "strong";
  p.speed.tempo_factor = 0.5;
  p.speed.acceleration_sharpness = 0.8;
  p.range.scale_A = 1.5;
  p.range.scale_B = 0.5;
  p.range.bounce_scale = 2.0;
  p.posture[PostureGroup::head].pitch_deg = 10.0;
  p.posture[PostureGroup::spine].pitch_deg = 6.0;
  return p;
}

PreparedClip prepared(const test::SyntheticHumanoid& h) {
  Result<PreparedClip> prepared = prepareClip(h.clip, h.mapping, h.segmentation);
  EXPECT_TRUE(prepared.ok()) << prepared.error().message();
  return std::move(prepared.value());
}

// The ratio and the difference the report gives (pipeline/report_json.hpp).
double ratio(double before, double after) {
  return after / before;
}

void expectFinite(const Clip& clip) {
  for (const Transform& t : clip.frames) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(std::isfinite(t.translation[c]) && std::isfinite(t.scale[c]));
    }
    for (int c = 0; c < 4; ++c) {
      ASSERT_TRUE(std::isfinite(t.rotation[c]));
    }
  }
}

TEST(Chain, NeutralProfileIsTheIdentity) {
  const auto h = syntheticHumanoid();
  const PreparedClip input = prepared(h);
  const Result<EmotionProfile> neutral = loadEmotion("neutral");
  ASSERT_TRUE(neutral.ok()) << neutral.error().message();
  const auto result = applyEmotion(input, *neutral, {});
  ASSERT_TRUE(result.ok()) << result.error().message();
  EXPECT_LT(maxDifference(result->clip, h.clip), 1e-6);
  EXPECT_EQ(result->clip.frameCount(), h.clip.frameCount());
}

TEST(Chain, IdentityAtTheInputRateReturnsTheInputBitForBit) {
  const auto h = syntheticHumanoid();
  const PreparedClip input = prepared(h);
  const Result<EmotionProfile> neutral = loadEmotion("neutral");
  ASSERT_TRUE(neutral.ok()) << neutral.error().message();
  const auto result = applyEmotion(input, *neutral, {});
  ASSERT_TRUE(result.ok()) << result.error().message();
  ASSERT_EQ(result->clip.frames.size(), h.clip.frames.size());
  for (size_t i = 0; i < h.clip.frames.size(); ++i) {
    ASSERT_TRUE(result->clip.frames[i].translation == h.clip.frames[i].translation &&
                result->clip.frames[i].rotation == h.clip.frames[i].rotation &&
                result->clip.frames[i].scale == h.clip.frames[i].scale)
        << "transform " << i;
  }
  EXPECT_EQ(result->clip.fps, h.clip.fps);
  EXPECT_EQ(result->warp.output_fps, h.clip.fps);
  ASSERT_EQ(result->warp.outputFrameCount(), h.clip.frameCount());
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    EXPECT_EQ(result->warp.source_frame[static_cast<size_t>(k)], static_cast<double>(k));
  }
  // At another rate the identity profile still resamples.
  ChainOptions options;
  options.output_fps = 2.0 * h.clip.fps;
  const auto faster = applyEmotion(input, *neutral, options);
  ASSERT_TRUE(faster.ok()) << faster.error().message();
  EXPECT_GT(faster->clip.frameCount(), h.clip.frameCount());
}

TEST(Chain, IntensityZeroIsTheIdentityForEveryShippedEmotion) {
  const auto h = syntheticHumanoid();
  const PreparedClip input = prepared(h);
  for (const ShippedEmotion& shipped : listShippedEmotions()) {
    const Result<EmotionProfile> profile = loadEmotion(shipped.name);
    ASSERT_TRUE(profile.ok()) << profile.error().message();
    ChainOptions options;
    options.intensity = 0.0;
    const auto result = applyEmotion(input, *profile, options);
    ASSERT_TRUE(result.ok()) << result.error().message();
    EXPECT_EQ(result->clip.frameCount(), h.clip.frameCount()) << shipped.name;
    EXPECT_LT(maxDifference(result->clip, h.clip), 1e-6) << shipped.name;
  }
}

TEST(Chain, StrongProfileKeepsSkeletonAndGivesFiniteValidOutput) {
  const auto h = syntheticHumanoid();
  const PreparedClip input = prepared(h);
  ChainOptions options;
  options.intensity = 2.0;
  const auto result = applyEmotion(input, strongProfile(), options);
  ASSERT_TRUE(result.ok()) << result.error().message();
  const Clip& out = result->clip;
  expectFinite(out);
  EXPECT_FALSE(out.validate().has_value());
  EXPECT_EQ(out.skeleton.names, h.clip.skeleton.names);
  EXPECT_EQ(out.skeleton.parents, h.clip.skeleton.parents);
  EXPECT_EQ(out.name, h.clip.name);
  // Tempo 0.5 at intensity 2 is 0.25: four times as long.
  EXPECT_NEAR(out.duration(), 4.0 * h.clip.duration(), 1.0 / out.fps);
}

TEST(Chain, SummaryMeasuresWhatTheModifiersDid) {
  // The elbow bent by 20 more degrees: scale_A 1.5 about the mean then stays clear of
  // straight, where the hinge limit (modify/hinge_limits.hpp) would stop the swing.
  const auto h = syntheticHumanoid(20.0F, 20.0F);
  const PreparedClip input = prepared(h);
  const auto result = applyEmotion(input, strongProfile(), {});
  ASSERT_TRUE(result.ok()) << result.error().message();
  const EmotionSummary& summary = result->summary;
  EXPECT_EQ(summary.profile_name, "strong");
  EXPECT_EQ(summary.domains,
            (std::vector<Domain>{Domain::range, Domain::posture, Domain::trunk, Domain::shoulders,
                                 Domain::arms, Domain::stride, Domain::speed}));
  const ClipMeasurements& before = summary.measured_before;
  const ClipMeasurements& after = summary.measured_after;
  EXPECT_EQ(before.duration_s, input.measured().duration_s);
  EXPECT_NEAR(ratio(before.duration_s, after.duration_s), 2.0, 0.02);
  EXPECT_NEAR(ratio(before.range_amplitude_deg[0], after.range_amplitude_deg[0]), 1.5, 0.05);
  EXPECT_NEAR(ratio(before.range_amplitude_deg[1], after.range_amplitude_deg[1]), 0.5, 0.05);
  EXPECT_NEAR(ratio(before.bounce_amplitude_m, after.bounce_amplitude_m), 2.0, 0.1);
  EXPECT_NEAR(after.head_pitch_deg - before.head_pitch_deg, 16.0, 0.5);
  EXPECT_NEAR(after.spine_pitch_deg - before.spine_pitch_deg, 6.0, 0.3);
  ASSERT_EQ(summary.periods.size(), 4U);
  const PeriodTiming& first = summary.periods[0];
  EXPECT_EQ(first.category, PeriodCategory::outgoing);
  EXPECT_DOUBLE_EQ(first.source_end_s, 0.5);
  EXPECT_NEAR(first.output_end_s, 1.0, 1e-3);
  ASSERT_TRUE(first.time_factor.has_value());
  EXPECT_NEAR(*first.time_factor, 0.5, 1e-3);
}

TEST(Chain, DomainsRunPartOfTheChain) {
  const auto h = syntheticHumanoid();
  const PreparedClip input = prepared(h);
  ChainOptions options;
  options.domains = {Domain::speed};
  const auto result = applyEmotion(input, strongProfile(), options);
  ASSERT_TRUE(result.ok()) << result.error().message();
  const ClipMeasurements& before = result->summary.measured_before;
  const ClipMeasurements& after = result->summary.measured_after;
  EXPECT_NEAR(ratio(before.range_amplitude_deg[1], after.range_amplitude_deg[1]), 1.0, 0.02);
  EXPECT_NEAR(after.head_pitch_deg - before.head_pitch_deg, 0.0, 0.2);
  EXPECT_NEAR(ratio(before.duration_s, after.duration_s), 2.0, 0.02);

  options.domains = {Domain::posture};
  const auto posture = applyEmotion(input, strongProfile(), options);
  ASSERT_TRUE(posture.ok());
  EXPECT_EQ(posture->clip.frameCount(), h.clip.frameCount());
}

TEST(Chain, RejectsBadOptions) {
  const auto h = syntheticHumanoid();
  const PreparedClip input = prepared(h);
  ChainOptions options;
  options.intensity = 2.5;
  const auto intensity = applyEmotion(input, strongProfile(), options);
  ASSERT_FALSE(intensity.ok());
  EXPECT_EQ(intensity.error().message(), "--intensity: expected a number in [0, 2], got 2.500000");
  options.intensity = 1.0;
  options.output_fps = -1.0;
  const auto fps = applyEmotion(input, strongProfile(), options);
  ASSERT_FALSE(fps.ok());
  EXPECT_EQ(fps.error().where, "output fps");
}

} // namespace
} // namespace emotionize
