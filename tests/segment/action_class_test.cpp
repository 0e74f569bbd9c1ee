// Locomotion or gesture (segment/action_class.hpp): on hand-built tracks at the thresholds'
// edges, and on the shared walks and runs against the shared gestures (bow, bye, guide,
// waves), through the whole segmenter.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/bvh_reader.hpp"
#include "segment/action_class.hpp"
#include "segment/bandai_rig.hpp"
#include "segment/segmenter.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

const glm::vec3 kUp(0.0F, 1.0F, 0.0F);
constexpr float kHeight = 1.7F;

// Hips moving along +Z by `travel_m` over 60 frames, bobbing vertically (which must not count).
std::vector<glm::vec3> hipsTrack(float travel_m) {
  std::vector<glm::vec3> track;
  for (int k = 0; k <= 60; ++k) {
    const float t = static_cast<float>(k) / 60.0F;
    track.emplace_back(0.0F, 1.0F + 0.2F * t, travel_m * t);
  }
  return track;
}

std::vector<FootContact> contacts(const std::vector<Side>& sides) {
  std::vector<FootContact> out;
  int frame = 0;
  for (const Side side : sides) {
    out.push_back({side, frame, frame + 8});
    frame += 10;
  }
  return out;
}

TEST(ActionClass, TravelOnAlternatingFeetIsLocomotion) {
  const ActionClassification a = classifyAction(
      hipsTrack(2.0F), contacts({Side::left, Side::right, Side::left}), kUp, kHeight);
  EXPECT_EQ(a.action, ActionClass::locomotion);
  EXPECT_NEAR(a.travel_m, 2.0F, 1e-5F); // the vertical rise is not travel
  EXPECT_EQ(a.contact_alternations, 2);
  EXPECT_EQ(actionClassName(a.action), "locomotion");
}

TEST(ActionClass, TravelBelowHalfABodyHeightIsAGesture) {
  const float justShort = kLocomotionTravelHeights * kHeight - 0.01F;
  const auto steps = contacts({Side::left, Side::right, Side::left, Side::right});
  EXPECT_EQ(classifyAction(hipsTrack(justShort), steps, kUp, kHeight).action, ActionClass::gesture);
  EXPECT_EQ(classifyAction(hipsTrack(justShort + 0.02F), steps, kUp, kHeight).action,
            ActionClass::locomotion);
}

TEST(ActionClass, TravelWithoutAlternatingFeetIsAGesture) {
  // Carried or sliding over the floor: one foot planted after another on the same side, or
  // a single alternation (one step).
  EXPECT_EQ(
      classifyAction(hipsTrack(3.0F), contacts({Side::left, Side::left, Side::left}), kUp, kHeight)
          .action,
      ActionClass::gesture);
  EXPECT_EQ(
      classifyAction(hipsTrack(3.0F), contacts({Side::left, Side::right}), kUp, kHeight).action,
      ActionClass::gesture);
  EXPECT_EQ(
      classifyAction({}, contacts({Side::left, Side::right, Side::left}), kUp, kHeight).action,
      ActionClass::gesture);
}

TEST(ActionClass, TravelIsTheLargestDistanceFromTheStart) {
  // Out 2 m and back: a walk that returns is still a walk.
  std::vector<glm::vec3> track = hipsTrack(2.0F);
  const std::vector<glm::vec3> back(track.rbegin(), track.rend());
  track.insert(track.end(), back.begin(), back.end());
  const ActionClassification a =
      classifyAction(track, contacts({Side::left, Side::right, Side::left}), kUp, kHeight);
  EXPECT_NEAR(a.travel_m, 2.0F, 1e-5F);
  EXPECT_EQ(a.action, ActionClass::locomotion);
}

struct SharedCase {
  std::string path;
  ActionClass expected;
};

void PrintTo(const SharedCase& c, std::ostream* os) {
  *os << c.path;
}

class SharedActions : public ::testing::TestWithParam<SharedCase> {};

TEST_P(SharedActions, SegmenterClassifiesTheAction) {
  const SharedCase& c = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(c.path);
  Result<MotionFile> file = readBvh(test::sharedData(c.path), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Clip& clip = file->clips.front();
  const Segmentation s = segmentClip(clip, test::bandaiMapping(clip), {});
  EXPECT_EQ(s.action.action, c.expected) << c.path << ": travel " << s.action.travel_m << " m, "
                                         << s.action.contact_alternations << " alternations";
}

const std::string kCalibration = "bandai-namco/calibration/dataset-1_";

INSTANTIATE_TEST_SUITE_P(
    Calibration, SharedActions,
    ::testing::Values(SharedCase{kCalibration + "walk_normal_001.bvh", ActionClass::locomotion},
                      SharedCase{kCalibration + "walk_sad_001.bvh", ActionClass::locomotion},
                      SharedCase{kCalibration + "walk_angry_001.bvh", ActionClass::locomotion},
                      SharedCase{kCalibration + "run_normal_001.bvh", ActionClass::locomotion},
                      SharedCase{kCalibration + "run_happy_001.bvh", ActionClass::locomotion},
                      SharedCase{kCalibration + "bow_normal_001.bvh", ActionClass::gesture},
                      SharedCase{kCalibration + "bow_angry_001.bvh", ActionClass::gesture},
                      SharedCase{kCalibration + "bye_normal_001.bvh", ActionClass::gesture},
                      SharedCase{kCalibration + "bye_sad_001.bvh", ActionClass::gesture},
                      SharedCase{kCalibration + "guide_normal_001.bvh", ActionClass::gesture},
                      SharedCase{kCalibration + "guide_happy_001.bvh", ActionClass::gesture}));

const std::string kBatch = "bandai-namco/neutral-batch/dataset-2_";

INSTANTIATE_TEST_SUITE_P(
    NeutralBatch, SharedActions,
    ::testing::Values(SharedCase{kBatch + "walk_normal_001.bvh", ActionClass::locomotion},
                      SharedCase{kBatch + "walk-turn-left_normal_001.bvh", ActionClass::locomotion},
                      SharedCase{kBatch + "run_normal_001.bvh", ActionClass::locomotion},
                      SharedCase{kBatch + "wave-both-hands_normal_001.bvh", ActionClass::gesture},
                      SharedCase{kBatch + "wave-right-hand_normal_001.bvh", ActionClass::gesture},
                      SharedCase{kBatch + "raise-up-both-hands_normal_001.bvh",
                                 ActionClass::gesture}));

} // namespace
} // namespace emotionize
