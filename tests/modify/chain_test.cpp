#include <gtest/gtest.h>

#include <cmath>

#include "emotion/library.hpp"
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
  const Result<EmotionProfile> neutral = loadEmotion("neutral");
  ASSERT_TRUE(neutral.ok()) << neutral.error().message();
  const auto result = applyEmotion(h.clip, h.mapping, h.segmentation, *neutral, {});
  ASSERT_TRUE(result.ok()) << result.error().message();
  EXPECT_LT(maxDifference(result->clip, h.clip), 1e-6);
  EXPECT_EQ(result->clip.frameCount(), h.clip.frameCount());
}

TEST(Chain, IdentityAtTheInputRateReturnsTheInputBitForBit) {
  const auto h = syntheticHumanoid();
  const Result<EmotionProfile> neutral = loadEmotion("neutral");
  ASSERT_TRUE(neutral.ok()) << neutral.error().message();
  const auto result = applyEmotion(h.clip, h.mapping, h.segmentation, *neutral, {});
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
  const auto faster = applyEmotion(h.clip, h.mapping, h.segmentation, *neutral, options);
  ASSERT_TRUE(faster.ok()) << faster.error().message();
  EXPECT_GT(faster->clip.frameCount(), h.clip.frameCount());
}

TEST(Chain, IntensityZeroIsTheIdentityForEveryShippedEmotion) {
  const auto h = syntheticHumanoid();
  for (const ShippedEmotion& shipped : listShippedEmotions()) {
    const Result<EmotionProfile> profile = loadEmotion(shipped.name);
    ASSERT_TRUE(profile.ok()) << profile.error().message();
    ChainOptions options;
    options.intensity = 0.0;
    const auto result = applyEmotion(h.clip, h.mapping, h.segmentation, *profile, options);
    ASSERT_TRUE(result.ok()) << result.error().message();
    EXPECT_EQ(result->clip.frameCount(), h.clip.frameCount()) << shipped.name;
    EXPECT_LT(maxDifference(result->clip, h.clip), 1e-6) << shipped.name;
  }
}

TEST(Chain, StrongProfileKeepsSkeletonAndGivesFiniteValidOutput) {
  const auto h = syntheticHumanoid();
  ChainOptions options;
  options.intensity = 2.0;
  const auto result = applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), options);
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

TEST(Chain, ReportMeasuresWhatTheModifiersDid) {
  // The elbow bent by 20 more degrees: scale_A 1.5 about the mean then stays clear of
  // straight, where the hinge limit (modify/hinge_limits.hpp) would stop the swing.
  const auto h = syntheticHumanoid(20.0F, 20.0F);
  const auto result = applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), {});
  ASSERT_TRUE(result.ok()) << result.error().message();
  const auto& report = result->report;
  EXPECT_EQ(report["profile"]["name"], "strong");
  EXPECT_EQ(report["domains"], nlohmann::ordered_json({"range", "posture", "speed"}));
  const auto& measured = report["measured"];
  EXPECT_NEAR(measured["tempo"]["ratio"].get<double>(), 2.0, 0.02);
  EXPECT_NEAR(measured["range"]["A"]["ratio"].get<double>(), 1.5, 0.05);
  EXPECT_NEAR(measured["range"]["B"]["ratio"].get<double>(), 0.5, 0.05);
  EXPECT_NEAR(measured["range"]["bounce"]["ratio"].get<double>(), 2.0, 0.1);
  EXPECT_NEAR(measured["posture"]["head_pitch_deg"]["change"].get<double>(), 16.0, 0.5);
  EXPECT_NEAR(measured["posture"]["spine_pitch_deg"]["change"].get<double>(), 6.0, 0.3);
  ASSERT_EQ(report["periods"].size(), 4U);
  const auto& first = report["periods"][0];
  EXPECT_EQ(first["category"], "outgoing");
  EXPECT_DOUBLE_EQ(first["source_end_s"].get<double>(), 0.5);
  EXPECT_NEAR(first["output_end_s"].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(first["time_factor"].get<double>(), 0.5, 1e-3);
}

TEST(Chain, DomainsRunPartOfTheChain) {
  const auto h = syntheticHumanoid();
  ChainOptions options;
  options.domains = {Domain::speed};
  const auto result = applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), options);
  ASSERT_TRUE(result.ok()) << result.error().message();
  const auto& measured = result->report["measured"];
  EXPECT_NEAR(measured["range"]["B"]["ratio"].get<double>(), 1.0, 0.02);
  EXPECT_NEAR(measured["posture"]["head_pitch_deg"]["change"].get<double>(), 0.0, 0.2);
  EXPECT_NEAR(measured["tempo"]["ratio"].get<double>(), 2.0, 0.02);

  options.domains = {Domain::posture};
  const auto posture = applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), options);
  ASSERT_TRUE(posture.ok());
  EXPECT_EQ(posture->clip.frameCount(), h.clip.frameCount());
}

TEST(Chain, RejectsBadOptionsAndSegmentations) {
  const auto h = syntheticHumanoid();
  ChainOptions options;
  options.intensity = 2.5;
  const auto intensity = applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), options);
  ASSERT_FALSE(intensity.ok());
  EXPECT_EQ(intensity.error().message(), "--intensity: expected a number in [0, 2], got 2.500000");

  Segmentation gap = h.segmentation;
  gap.periods[2].start_frame = 31;
  const auto bad = applyEmotion(h.clip, h.mapping, gap, strongProfile(), {});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(),
            "segmentation: periods[2]: frames 31..45 do not continue the tiling at frame 30");

  Segmentation short_ = h.segmentation;
  short_.periods.pop_back();
  const auto shortResult = applyEmotion(h.clip, h.mapping, short_, strongProfile(), {});
  ASSERT_FALSE(shortResult.ok());
  EXPECT_EQ(shortResult.error().message(),
            "segmentation: periods end at frame 45, expected the clip's last frame 60");
}

TEST(Chain, PremeasuredOverloadEqualsTheOtherAndOnlyTheOtherValidates) {
  const auto h = syntheticHumanoid();
  const ClipMeasurements measured = measureClip(h.clip, h.mapping, h.segmentation);
  const auto plain = applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), {});
  const auto premeasured =
      applyEmotion(h.clip, h.mapping, h.segmentation, strongProfile(), {}, measured);
  ASSERT_TRUE(plain.ok() && premeasured.ok());
  ASSERT_EQ(plain->clip.frames.size(), premeasured->clip.frames.size());
  EXPECT_EQ(maxDifference(plain->clip, premeasured->clip), 0.0);
  EXPECT_EQ(plain->report, premeasured->report);

  Clip flipped = h.clip;
  flipped.local(5, 0).rotation = -flipped.local(5, 0).rotation;
  const auto invalid = applyEmotion(flipped, h.mapping, h.segmentation, strongProfile(), {});
  ASSERT_FALSE(invalid.ok());
  EXPECT_EQ(invalid.error().where, "synthetic");
  EXPECT_NE(invalid.error().what.find("flips hemisphere"), std::string::npos);
}

} // namespace
} // namespace emotionize
