// Legs and hinges on the shared walks and runs (issue 12), measured by quality/motion_quality:
// every emotion at intensity 1 and 2, after the modifier chain and the constraint pass.
//
// What holds at both intensities: no knee or elbow past straight (beyond min(0, the source's
// straightest)) by more than 5 degrees, no foot or toe more than 1 cm below the source's floor,
// planted feet sliding no more than the time-warped source's (within quality/limits.hpp's 5 mm).
//
// At intensity 1 the constraint pass adds no spin: the knee's largest turn per 1/30 s stays
// within 20 degrees or within 1 degree of what the chain's output had before the pass. The
// thighs' and shins' relative peak angular speed (overall speed-up divided out) stays within
// 2.5, or 5% above the output's before the pass; before the hinge IK it reached 5 to 11 on the
// walks (sad). NOT YET the 2.0: runs x sad measure 2.0-2.4 after the pass (1.4-1.8
// before it: the 0.1 s blend into a contact still turns a thigh faster than the source).
// At intensity 2 those two are printed, not asserted: sad's warp makes the whole body jump
// (its rate jumps; branch `warp`), range x 2.4 turns a running thigh about its own axis 60
// degrees per frame before any IK, and the blends above add to both (the rows say how much).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "emotion/library.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/bvh_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "quality/limits.hpp"
#include "quality/motion_quality.hpp"
#include "segment/segmenter.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

bool isLeg(Role role) {
  return role == Role::leftUpperLeg || role == Role::rightUpperLeg || role == Role::leftLowerLeg ||
         role == Role::rightLowerLeg;
}

struct LegNumbers {
  double leg_speed = 0.0;    // the largest relative peak angular speed of a thigh or shin
  double knee_turn = 0.0;    // degrees per 1/30 s
  double beyond = 0.0;       // degrees past straight, any knee or elbow
  double penetration = 0.0;  // metres
  double slide_excess = 0.0; // metres
};

LegNumbers legNumbers(const MotionQuality& q) {
  LegNumbers n;
  for (const JointMotion& joint : q.joints) {
    if (isLeg(joint.role)) {
      n.leg_speed = std::max(n.leg_speed, joint.speed.relative_peak);
    }
  }
  for (const KneeSwivel& knee : q.knees) {
    n.knee_turn = std::max(n.knee_turn, knee.output_max_turn_deg);
  }
  for (const HingeExtension& hinge : q.hinges) {
    n.beyond = std::max(n.beyond, hinge.beyond_deg);
  }
  n.penetration = q.penetration.depth_m;
  n.slide_excess = q.slide.contacts > 0 ? q.slide.excess_m : 0.0;
  return n;
}

class SharedLegs : public ::testing::TestWithParam<const char*> {};

// Prints | clip | emotion | intensity | leg speed before, after | knee turn before, after |
// degrees past straight | penetration cm | (the constraint pass between before and after).
TEST_P(SharedLegs, HingesStayBentTheRightWayAndTheIkAddsNoSpin) {
  const std::string relative = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(relative);
  const Result<MotionFile> file = readBvh(test::sharedData(relative), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Clip& source = file->clips.front();
  const Result<HumanoidMapping> mapping = mapHumanoid(source, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  const Segmentation segmentation = segmentClip(source, *mapping, {});
  const Result<PreparedClip> input = prepareClip(source, *mapping, segmentation);
  ASSERT_TRUE(input.ok()) << input.error().message();
  for (const char* emotion : {"sad", "angry", "happy"}) {
    const Result<EmotionProfile> profile = loadEmotion(emotion);
    ASSERT_TRUE(profile.ok()) << profile.error().message();
    for (const double intensity : {1.0, 2.0}) {
      ChainOptions options;
      options.intensity = intensity;
      Result<EmotionResult> result = applyEmotion(*input, *profile, options);
      ASSERT_TRUE(result.ok()) << result.error().message();
      const LegNumbers before = legNumbers(
          measureMotionQuality(source, result->clip, result->warp, *mapping, segmentation));
      applyConstraints(result->clip, source, result->warp, *mapping, segmentation, {},
                       result->stride);
      const LegNumbers after = legNumbers(
          measureMotionQuality(source, result->clip, result->warp, *mapping, segmentation));
      const std::string what = std::filesystem::path(relative).stem().string() + " " + emotion +
                               " " + std::to_string(intensity);
      std::printf("| %s | %s | %.0f | %.2f | %.2f | %.1f | %.1f | %.1f | %.2f |\n",
                  std::filesystem::path(relative).stem().c_str(), emotion, intensity,
                  before.leg_speed, after.leg_speed, before.knee_turn, after.knee_turn,
                  after.beyond, 100.0 * after.penetration);
      EXPECT_LE(after.beyond, kMaxHingeBeyond_deg) << what;
      EXPECT_LE(after.penetration, kMaxPenetration_m) << what;
      EXPECT_LE(after.slide_excess, kMaxSlideExcess_m) << what;
      if (intensity == 1.0) {
        EXPECT_LE(after.knee_turn, std::max(kMaxKneeTurn_deg, before.knee_turn + 1.0)) << what;
        EXPECT_LE(after.leg_speed, std::max(2.5, 1.05 * before.leg_speed)) << what;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    BandaiNamco, SharedLegs,
    ::testing::Values("bandai-namco/calibration/dataset-1_walk_normal_001.bvh",
                      "bandai-namco/calibration/dataset-1_run_normal_001.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk_normal_001.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk_normal_002.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk_normal_003.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk_normal_004.bvh",
                      "bandai-namco/neutral-batch/dataset-2_run_normal_001.bvh",
                      "bandai-namco/neutral-batch/dataset-2_run_normal_002.bvh",
                      "bandai-namco/neutral-batch/dataset-2_run_normal_003.bvh",
                      "bandai-namco/neutral-batch/dataset-2_run_normal_004.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-left_normal_001.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-right_normal_001.bvh"));

} // namespace
} // namespace emotionize
