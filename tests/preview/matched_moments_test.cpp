// The filmstrip's matched moments: the same source phase in every row, through each row's warp.

#include <gtest/gtest.h>

#include "preview/matched_moments.hpp"
#include "preview/report_source.hpp"

namespace emotionize {
namespace {

TimeWarp warpOf(std::vector<double> sourceFrames) {
  TimeWarp warp;
  warp.source_frame = std::move(sourceFrames);
  return warp;
}

TEST(MatchedMoments, SourceFramesAreTheMiddlesOfEightEqualSlices) {
  const std::vector<double> frames = matchedSourceFrames(61);
  ASSERT_EQ(frames.size(), 8U);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(frames[i], (i + 0.5) * 7.5) << i;
  }
  EXPECT_EQ(matchedSourceFrames(1), std::vector<double>(8, 0.0));
}

TEST(MatchedMoments, AWarpTwiceAsSlowGivesColumnsAtTwiceTheFrames) {
  std::vector<double> source; // 121 output frames showing source frames 0, 0.5, ..., 60
  for (int k = 0; k <= 120; ++k) {
    source.push_back(k / 2.0);
  }
  const std::vector<double> columns = matchedOutputFrames(warpOf(source), matchedSourceFrames(61));
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(columns[i], 2.0 * (i + 0.5) * 7.5, 1e-9) << i;
  }
}

TEST(MatchedMoments, AnUnevenWarpMovesEachColumnToTheFrameShowingItsPhase) {
  // The first half of the source (frames 0..30) takes 10 output frames, the second 50.
  std::vector<double> source;
  for (int k = 0; k <= 10; ++k) {
    source.push_back(3.0 * k);
  }
  for (int k = 1; k <= 50; ++k) {
    source.push_back(30.0 + 0.6 * k);
  }
  const std::vector<double> columns = matchedOutputFrames(warpOf(source), matchedSourceFrames(61));
  EXPECT_NEAR(columns[0], 3.75 / 3.0, 1e-9);                  // source 3.75
  EXPECT_NEAR(columns[3], 26.25 / 3.0, 1e-9);                 // source 26.25
  EXPECT_NEAR(columns[4], 10.0 + (33.75 - 30.0) / 0.6, 1e-9); // source 33.75
  EXPECT_NEAR(columns[7], 10.0 + (56.25 - 30.0) / 0.6, 1e-9);
}

TEST(ReportWarp, IsLinearBetweenPeriodBoundariesAndExactAtThem) {
  // Source periods 0-30 and 30-60; output boundaries at 0, 60 and 90 frames.
  const TimeWarp warp = piecewiseLinearWarp({0, 30, 60}, {0, 60, 90}, 61, 91, 30.0);
  ASSERT_EQ(warp.outputFrameCount(), 91);
  EXPECT_DOUBLE_EQ(warp.source_frame[0], 0.0);
  EXPECT_DOUBLE_EQ(warp.source_frame[30], 15.0);
  EXPECT_DOUBLE_EQ(warp.source_frame[60], 30.0);
  EXPECT_DOUBLE_EQ(warp.source_frame[75], 45.0);
  EXPECT_DOUBLE_EQ(warp.source_frame[90], 60.0);
  for (int k = 1; k < 91; ++k) {
    EXPECT_GE(warp.source_frame[k], warp.source_frame[k - 1]) << k;
  }
}

} // namespace
} // namespace emotionize
