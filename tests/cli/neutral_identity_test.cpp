// `--emotion neutral` gives the input back: every joint's local transform at every frame, within
// 1e-6 (float storage), through the whole pipeline including the constraint pass, which must not
// touch feet that already are where the source has them.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

using test::quoted;

class NeutralIdentityTest : public test::ScratchTest {
protected:
  // Converts `input` with the neutral profile and compares the output's clip with the input's.
  void expectInputBack(const std::filesystem::path& input, const std::string& output) {
    const test::CliResult result =
        run(quoted(input) + " -o " + quoted(scratch_) + " --emotion neutral -q");
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const Result<MotionFile> before = readMotionFile(input, ReadOptions{});
    const Result<MotionFile> after = readMotionFile(scratch_ / output, ReadOptions{});
    ASSERT_TRUE(before) << before.error().what;
    ASSERT_TRUE(after) << after.error().what;
    const Clip& a = before->clips.front();
    const Clip& b = after->clips.front();
    ASSERT_EQ(a.frameCount(), b.frameCount());
    int compared = 0;
    for (int j = 0; j < a.jointCount(); ++j) {
      const int jb = b.skeleton.find(a.skeleton.names[j]);
      ASSERT_GE(jb, 0) << a.skeleton.names[j];
      for (int k = 0; k < a.frameCount(); ++k) {
        const Transform& ta = a.local(k, j);
        const Transform& tb = b.local(k, jb);
        ASSERT_LT(glm::length(ta.translation - tb.translation), 1e-6F)
            << a.skeleton.names[j] << " frame " << k;
        ASSERT_LT(std::abs(std::abs(glm::dot(ta.rotation, tb.rotation)) - 1.0F), 1e-6F)
            << a.skeleton.names[j] << " frame " << k;
        ++compared;
      }
    }
    EXPECT_GT(compared, 1000);
  }
};

TEST_F(NeutralIdentityTest, SampleWalkBvhComesBackUnchanged) {
  expectInputBack(test::sourceDir() / "samples/walk.bvh", "walk.neutral.glb");
}

TEST_F(NeutralIdentityTest, SampleWaveGltfComesBackUnchanged) {
  expectInputBack(test::sourceDir() / "samples/wave.gltf", "wave.neutral.gltf");
}

// A real walk whose straight planted legs the foot lock used to bend (and lower the pelvis).
TEST_F(NeutralIdentityTest, SharedMocapWalkComesBackUnchanged) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  expectInputBack(test::sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh"),
                  "dataset-1_walk_normal_001.neutral.glb");
}

} // namespace
} // namespace emotionize
