// Periods and foot contacts of the Bandai Namco walks, runs and waves in ../shared/data.
//
// How the expected numbers were counted (by eye, once, not by this code): for every clip we
// printed per frame the model-space height and horizontal speed of Foot_L/R and Toes_L/R and
// the main effector's body-space position (a throwaway program over readBvh + FK), then
// - steps: counted the plateaus where a toe stays within 2 cm of the clip's lowest toe height
//   and moves slower than 0.4 m/s. dataset-1 walk: left 6 (10-26, 44-60, ..., 173-189), right 7
//   (0-10, 27-43, ..., 189-194); dataset-2 run 001: left 0-1, 20-24, 44-46, 65-67, right
//   10-13, 32-35, 54-57; and likewise for the others (the partial plants at the clip's ends
//   count, since the foot is planted there);
// - walk/run periods: the main effector is a foot; each forward swing and each stance (the
//   foot moving back relative to the hips) is one period, so periods and steps differ by at
//   most one (partial half-cycles at the ends);
// - waves: the lateral (body x) extremes of the right hand. wave-right-hand 001: minima at
//   21, 42, 66, 90, 114, 137, 160 and maxima at 31, 53, 78, 102, 125, 148: a raise, 12 strokes
//   and the lowering. 002: 14 strokes between 23 and 181; 004: 14 strokes between 28 and 185.
//   In 003 the last stroke (171 to 181) runs into lowering the arm with neither a stop nor a
//   reversal (the speed dips only to 66% of its neighbours while the path turns downwards),
//   so it shares the lowering's period: 13 stroke periods.

#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/bvh_reader.hpp"
#include "segment/bandai_rig.hpp"
#include "segment/segmenter.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

struct Expected {
  std::string path;
  Role effector;
  int periods;
  int contacts;
};

Segmentation segmentShared(const std::string& relative, Clip& clip) {
  Result<MotionFile> file = readBvh(test::sharedData(relative), {});
  EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message());
  if (!file.ok() || file->clips.empty()) {
    return {};
  }
  clip = file->clips.front();
  return segmentClip(clip, test::bandaiMapping(clip), {});
}

void PrintTo(const Expected& e, std::ostream* os) {
  *os << e.path;
}

class Locomotion : public ::testing::TestWithParam<Expected> {};

TEST_P(Locomotion, PeriodsAndContactsMatchTheCountedSteps) {
  const Expected& e = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(e.path);
  Clip clip;
  const Segmentation s = segmentShared(e.path, clip);
  EXPECT_EQ(s.main_effector, e.effector);
  EXPECT_EQ(static_cast<int>(s.contacts.size()), e.contacts);
  EXPECT_EQ(static_cast<int>(s.periods.size()), e.periods);
  EXPECT_LE(std::abs(static_cast<int>(s.periods.size()) - e.contacts), 1);
  // Steps alternate feet (the plants already under way at frame 0 aside: at a standing start
  // both feet are down).
  std::vector<FootContact> steps;
  for (const FootContact& c : s.contacts) {
    if (c.start_frame > 0) {
      steps.push_back(c);
    }
  }
  for (size_t i = 1; i < steps.size(); ++i) {
    EXPECT_NE(steps[i].side, steps[i - 1].side) << "step at frame " << steps[i].start_frame;
  }
  ASSERT_FALSE(s.periods.empty());
  EXPECT_EQ(s.periods.back().end_frame, clip.frameCount() - 1);
}

INSTANTIATE_TEST_SUITE_P(
    BandaiNamco, Locomotion,
    ::testing::Values(
        Expected{"bandai-namco/calibration/dataset-1_walk_normal_001.bvh", Role::leftFoot, 12, 13},
        Expected{"bandai-namco/calibration/dataset-1_run_normal_001.bvh", Role::rightFoot, 3, 3},
        Expected{"bandai-namco/neutral-batch/dataset-2_walk_normal_001.bvh", Role::rightFoot, 17,
                 17},
        Expected{"bandai-namco/neutral-batch/dataset-2_walk_normal_002.bvh", Role::rightFoot, 16,
                 17},
        Expected{"bandai-namco/neutral-batch/dataset-2_walk_normal_003.bvh", Role::leftFoot, 17,
                 18},
        Expected{"bandai-namco/neutral-batch/dataset-2_walk_normal_004.bvh", Role::rightFoot, 18,
                 18},
        Expected{"bandai-namco/neutral-batch/dataset-2_run_normal_001.bvh", Role::leftFoot, 6, 7},
        Expected{"bandai-namco/neutral-batch/dataset-2_run_normal_002.bvh", Role::rightFoot, 7, 6},
        Expected{"bandai-namco/neutral-batch/dataset-2_run_normal_003.bvh", Role::leftFoot, 7, 7},
        Expected{"bandai-namco/neutral-batch/dataset-2_run_normal_004.bvh", Role::leftFoot, 6, 7}));

class Wave : public ::testing::TestWithParam<Expected> {};

TEST_P(Wave, OnePeriodPerStrokeBetweenRaiseAndLowering) {
  const Expected& e = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(e.path);
  Clip clip;
  const Segmentation s = segmentShared(e.path, clip);
  EXPECT_EQ(s.main_effector, Role::rightHand);
  ASSERT_EQ(static_cast<int>(s.periods.size()), e.periods) << "raise + strokes + lowering";
  // Strokes are side to side and each takes about a third of a second.
  for (size_t i = 1; i + 1 < s.periods.size(); ++i) {
    const int frames = s.periods[i].end_frame - s.periods[i].start_frame;
    EXPECT_GE(frames, 8) << "stroke " << i;
    EXPECT_LE(frames, 16) << "stroke " << i;
    EXPECT_NE(s.periods[i].category, PeriodCategory::hold) << "stroke " << i;
  }
  // The character stands still while waving: both feet planted throughout.
  ASSERT_EQ(s.contacts.size(), 2U);
  EXPECT_EQ(s.contacts[0].end_frame - s.contacts[0].start_frame, clip.frameCount() - 1);
}

INSTANTIATE_TEST_SUITE_P(
    BandaiNamco, Wave,
    ::testing::Values(
        Expected{"bandai-namco/neutral-batch/dataset-2_wave-right-hand_normal_001.bvh",
                 Role::rightHand, 14, 2},
        Expected{"bandai-namco/neutral-batch/dataset-2_wave-right-hand_normal_002.bvh",
                 Role::rightHand, 16, 2},
        Expected{"bandai-namco/neutral-batch/dataset-2_wave-right-hand_normal_003.bvh",
                 Role::rightHand, 15, 2},
        Expected{"bandai-namco/neutral-batch/dataset-2_wave-right-hand_normal_004.bvh",
                 Role::rightHand, 16, 2}));

TEST(RaiseHand, RaiseHoldLower) {
  // Printed trajectory: the right hand rises over frames 0-19, stays up until about 32 and
  // comes down by the end.
  const std::string path =
      "bandai-namco/neutral-batch/dataset-2_raise-up-right-hand_normal_001.bvh";
  EMOTIONIZE_REQUIRE_SHARED(path);
  Clip clip;
  const Segmentation s = segmentShared(path, clip);
  ASSERT_EQ(s.periods.size(), 3U);
  EXPECT_EQ(s.periods[0].category, PeriodCategory::outgoing);
  EXPECT_EQ(s.periods[1].category, PeriodCategory::hold);
  EXPECT_EQ(s.periods[2].category, PeriodCategory::incoming);
}

} // namespace
} // namespace emotionize
