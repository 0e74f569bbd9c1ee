#include <gtest/gtest.h>

#include <cmath>

#include "modify/dense_clip.hpp"
#include "modify/speed.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

// Two keys 0.625 s apart (a glTF clip read at its key spacing: 1.6 fps): the right arm swings
// from one extreme of the synthetic humanoid's swing to the other.
Clip twoKeyClip(const Clip& dense) {
  Clip clip = dense;
  clip.fps = 1.6;
  const int joints = clip.jointCount();
  clip.frames.assign(dense.frames.begin(), dense.frames.begin() + joints);
  clip.frames.insert(clip.frames.end(), dense.frames.begin() + 15 * joints,
                     dense.frames.begin() + 16 * joints);
  return clip;
}

TEST(DenseClip, SparseKeysAreResampledKeepingEveryKey) {
  const auto h = test::syntheticHumanoid();
  const Clip sparse = twoKeyClip(h.clip);
  const std::optional<Clip> dense = densified(sparse);
  ASSERT_TRUE(dense.has_value());
  // 1.6 fps x 19 = 30.4 fps, the first whole multiple at or above 30.
  EXPECT_DOUBLE_EQ(dense->fps, 1.6 * 19);
  EXPECT_EQ(dense->frameCount(), 20);
  EXPECT_DOUBLE_EQ(dense->duration(), sparse.duration());
  EXPECT_FALSE(dense->validate().has_value());
  const int arm = h.mapping.joint(Role::rightUpperArm);
  EXPECT_LT(test::quatDistance(dense->local(0, arm).rotation, sparse.local(0, arm).rotation),
            1e-6F);
  EXPECT_LT(test::quatDistance(dense->local(19, arm).rotation, sparse.local(1, arm).rotation),
            1e-6F);
  // Half-way between the keys, half-way between their rotations (-20 and +20 degrees).
  const glm::quat middle = glm::normalize(
      glm::slerp(sparse.local(0, arm).rotation, sparse.local(1, arm).rotation, 9.5F / 19.0F));
  EXPECT_LT(test::quatDistance(dense->local(9, arm).rotation, middle), 0.02F);
}

TEST(DenseClip, DenseClipsAreLeftAlone) {
  const auto h = test::syntheticHumanoid();
  EXPECT_FALSE(densified(h.clip).has_value()); // 30 fps
  Clip single = h.clip;
  single.fps = 1.0;
  single.frames.resize(static_cast<size_t>(single.jointCount()));
  EXPECT_FALSE(densified(single).has_value());
}

TEST(DenseClip, AngryTempoGivesThreeQuartersOfTheDuration) {
  const auto h = test::syntheticHumanoid();
  const Clip sparse = twoKeyClip(h.clip);
  SpeedSettings angry;
  angry.tempo_factor = 4.0 / 3.0;
  const auto durationRatio = [&](const Clip& clip) {
    const TimeWarp warp = buildTimeWarp(clip, h.mapping, test::onePeriod(clip), angry, clip.fps);
    return resampleClip(clip, warp).duration() / clip.duration();
  };
  // At 1.6 fps the warp can only round the output to whole frames: one step, x1.
  EXPECT_GT(std::abs(durationRatio(sparse) - 0.75), 0.2);
  const std::optional<Clip> dense = densified(sparse);
  ASSERT_TRUE(dense.has_value());
  EXPECT_NEAR(durationRatio(*dense), 0.75, 1.0 / dense->fps / dense->duration());
}

} // namespace
} // namespace emotionize
