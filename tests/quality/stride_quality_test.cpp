// The stride on the shared walk and run (modify/stride.hpp with the constraint pass): the hips
// cover factor times the ground, the feet are planted on the moved footprints (within 1 cm)
// and stay planted (the motion-quality slide check: no more drift than the source's), the
// footprints of one foot lie about factor times as far apart, and --keep-path keeps the path.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emotion/prepared_clip.hpp"
#include "io/motion_reader.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "modify/foot_drift.hpp"
#include "quality/limits.hpp"
#include "quality/motion_quality.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

struct StrideCase {
  std::string path;
  double factor;
};

void PrintTo(const StrideCase& c, std::ostream* os) {
  *os << c.path << " x" << c.factor;
}

class SharedStride : public ::testing::TestWithParam<StrideCase> {};

EmotionProfile strideProfile(double factor) {
  EmotionProfile p;
  p.name = "stride";
  p.acting.stride_factor = factor;
  return p;
}

// Horizontal distance between the middles of consecutive contacts of one foot: in `clip` at
// the output frames the outcomes give, or (source) at the source frames.
std::vector<double> footprintSpacing(const Clip& clip, const HumanoidMapping& mapping,
                                     const ConstraintResult& result, bool source) {
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  std::vector<double> spacing;
  for (const Side side : {Side::left, Side::right}) {
    const int foot = mapping.joint(side == Side::left ? Role::leftFoot : Role::rightFoot);
    std::optional<glm::vec3> previous;
    for (const ContactOutcome& c : result.contacts) {
      if (c.side != side || !c.held) {
        continue;
      }
      const int middle = source ? (c.source_first + c.source_last) / 2
                                : (c.held->output_first + c.held->output_last) / 2;
      const glm::vec3 p = jointTrack(clip, foot, middle, middle).front();
      if (previous) {
        const glm::vec3 d = p - *previous;
        spacing.push_back(glm::length(d - glm::dot(d, up) * up));
      }
      previous = p;
    }
  }
  return spacing;
}

TEST_P(SharedStride, FeetArePlantedOnTheScaledFootprints) {
  const StrideCase& c = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(c.path);
  Result<MotionFile> file = readMotionFile(test::sharedData(c.path), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  Result<PreparedClip> input = prepareClip(file->clips.front(), MappingOverrides{}, {});
  ASSERT_TRUE(input.ok()) << input.error().message();
  ASSERT_EQ(input->segmentation().action.action, ActionClass::locomotion);
  const Clip& source = input->clip();
  const HumanoidMapping& mapping = input->mapping();

  Result<EmotionResult> result = applyEmotion(*input, strideProfile(c.factor), ChainOptions{});
  ASSERT_TRUE(result.ok()) << result.error().message();
  const ConstraintResult held = applyConstraints(result->clip, source, result->warp, mapping,
                                                 input->segmentation(), {}, result->stride);
  ASSERT_FALSE(held.skipped) << *held.skipped;
  ASSERT_TRUE(held.hips_path);
  EXPECT_NEAR(held.hips_path->output / held.hips_path->source, c.factor, 0.03 * c.factor);
  ASSERT_GT(held.contact_count, 4);
  for (const ContactOutcome& contact : held.contacts) {
    if (contact.held) {
      EXPECT_LT(contact.held->max_target_error_mm, 10.0)
          << "contact at source frame " << contact.source_first;
    }
  }
  const MotionQuality quality =
      measureMotionQuality(source, result->clip, result->warp, mapping, input->segmentation());
  for (const QualityBreach& breach : qualityBreaches(quality)) {
    EXPECT_NE(breach.check, QualityCheck::slide) << describeBreach(breach);
  }
  const std::vector<double> before = footprintSpacing(source, mapping, held, true);
  const std::vector<double> after = footprintSpacing(result->clip, mapping, held, false);
  ASSERT_EQ(before.size(), after.size());
  double sumBefore = 0.0;
  double sumAfter = 0.0;
  for (size_t i = 0; i < before.size(); ++i) {
    sumBefore += before[i];
    sumAfter += after[i];
  }
  EXPECT_NEAR(sumAfter / sumBefore, c.factor, 0.1 * c.factor);

  ChainOptions keep;
  keep.keep_path = true;
  Result<EmotionResult> kept = applyEmotion(*input, strideProfile(c.factor), keep);
  ASSERT_TRUE(kept.ok());
  const ConstraintResult keptHeld = applyConstraints(kept->clip, source, kept->warp, mapping,
                                                     input->segmentation(), {}, kept->stride);
  ASSERT_TRUE(keptHeld.hips_path);
  EXPECT_NEAR(keptHeld.hips_path->output, keptHeld.hips_path->source, 1e-3);
}

const std::string kCalibration = "bandai-namco/calibration/dataset-1_";
const std::string kBatch = "bandai-namco/neutral-batch/dataset-2_";

// The acted sad and angry walks' stride over the neutral's (0.87 / 1.16, 1.49 / 1.16; issue
// 14), and each at intensity 2.
INSTANTIATE_TEST_SUITE_P(
    WalksAndRuns, SharedStride,
    ::testing::Values(StrideCase{kCalibration + "walk_normal_001.bvh", 0.75},
                      StrideCase{kCalibration + "walk_normal_001.bvh", 1.284},
                      StrideCase{kCalibration + "walk_normal_001.bvh", 0.5625},
                      StrideCase{kCalibration + "walk_normal_001.bvh", 1.649},
                      // The calibration run has three contacts: the batch's longer run, and a
                      // turning walk for a curved path.
                      StrideCase{kBatch + "run_normal_001.bvh", 0.75},
                      StrideCase{kBatch + "run_normal_001.bvh", 1.284},
                      StrideCase{kBatch + "walk-turn-left_normal_001.bvh", 0.75},
                      StrideCase{kBatch + "walk-turn-left_normal_001.bvh", 1.649}));

} // namespace
} // namespace emotionize
