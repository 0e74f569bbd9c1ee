// PreparedClip: only a valid clip with a segmentation tiling its frames is prepared, and it
// carries the measurements of that clip.

#include <gtest/gtest.h>

#include "emotion/prepared_clip.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::syntheticHumanoid;

TEST(PreparedClip, CarriesTheClipsMeasurements) {
  const auto h = syntheticHumanoid();
  const Result<PreparedClip> prepared = prepareClip(h.clip, h.mapping, h.segmentation);
  ASSERT_TRUE(prepared.ok()) << prepared.error().message();
  const ClipMeasurements direct = measureClip(h.clip, h.mapping, h.segmentation);
  EXPECT_EQ(prepared->measured().duration_s, direct.duration_s);
  EXPECT_EQ(prepared->measured().range_amplitude_deg, direct.range_amplitude_deg);
  EXPECT_EQ(prepared->measured().head_pitch_deg, direct.head_pitch_deg);
  EXPECT_EQ(prepared->measured().effector_speed_mps, direct.effector_speed_mps);
  EXPECT_EQ(prepared->clip().frames.size(), h.clip.frames.size());
  EXPECT_EQ(prepared->segmentation().periods.size(), h.segmentation.periods.size());
}

TEST(PreparedClip, RejectsSegmentationsThatDoNotTileTheClip) {
  const auto h = syntheticHumanoid();
  Segmentation gap = h.segmentation;
  gap.periods[2].start_frame = 31;
  const Result<PreparedClip> bad = prepareClip(h.clip, h.mapping, gap);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(),
            "segmentation: periods[2]: frames 31..45 do not continue the tiling at frame 30");

  Segmentation short_ = h.segmentation;
  short_.periods.pop_back();
  const Result<PreparedClip> shortResult = prepareClip(h.clip, h.mapping, short_);
  ASSERT_FALSE(shortResult.ok());
  EXPECT_EQ(shortResult.error().message(),
            "segmentation: periods end at frame 45, expected the clip's last frame 60");

  const Result<PreparedClip> none = prepareClip(h.clip, h.mapping, Segmentation{});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().where, "segmentation");
}

TEST(PreparedClip, RejectsAnInvalidClip) {
  const auto h = syntheticHumanoid();
  Clip flipped = h.clip;
  flipped.local(5, 0).rotation = -flipped.local(5, 0).rotation;
  const Result<PreparedClip> invalid = prepareClip(flipped, h.mapping, h.segmentation);
  ASSERT_FALSE(invalid.ok());
  EXPECT_EQ(invalid.error().where, "synthetic");
  EXPECT_NE(invalid.error().what.find("flips hemisphere"), std::string::npos);
  const Result<PreparedClip> mapped = prepareClip(flipped, MappingOverrides{}, SegmentOptions{});
  ASSERT_FALSE(mapped.ok()) << "validated before mapping";
  EXPECT_NE(mapped.error().what.find("flips hemisphere"), std::string::npos);
}

} // namespace
} // namespace emotionize
