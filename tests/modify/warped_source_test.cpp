// The time-warped source holds exactly the whole-skeleton sample of the joints it was asked for.

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "modify/warped_source.hpp"

namespace emotionize {
namespace {

// root -> a -> b, and root -> c; every joint turns over the clip.
Clip turningClip() {
  Clip clip;
  clip.name = "turning";
  clip.fps = 30.0;
  clip.skeleton.add("root", -1, Transform{{0.0F, 1.0F, 0.0F}});
  clip.skeleton.add("a", 0, Transform{{0.3F, 0.0F, 0.0F}});
  clip.skeleton.add("b", 1, Transform{{0.0F, -0.4F, 0.1F}});
  clip.skeleton.add("c", 0, Transform{{-0.3F, 0.0F, 0.0F}});
  clip.resizeFrames(5);
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < 4; ++j) {
      clip.local(k, j).rotation =
          glm::angleAxis(0.2F * static_cast<float>(k * (j + 1)), glm::vec3{0.0F, 0.6F, 0.8F});
    }
  }
  return clip;
}

TEST(WarpedSource, HoldsTheWholePoseSampleOfTheAskedJoints) {
  const Clip clip = turningClip();
  TimeWarp warp;
  warp.output_fps = 30.0;
  warp.source_frame = {0.0, 0.5, 1.25, 3.0, 4.0};
  const std::vector<int> asked = {2, -1};
  const WarpedSource warped(clip, warp, asked);
  ASSERT_EQ(warped.frameCount(), 5);
  for (int k = 0; k < warped.frameCount(); ++k) {
    std::vector<Transform> local;
    std::vector<Transform> model;
    sampleLocalPose(clip, warp.source_frame[k], local);
    localToModel(clip.skeleton, local, model);
    for (const int j : {0, 1, 2}) { // b and its ancestors
      EXPECT_EQ(warped.local(k, j).rotation, local[j].rotation) << k << ", " << j;
      EXPECT_EQ(warped.model(k, j).translation, model[j].translation) << k << ", " << j;
      EXPECT_EQ(warped.model(k, j).rotation, model[j].rotation) << k << ", " << j;
    }
  }
  EXPECT_THROW((void)warped.model(0, 3), std::logic_error); // c was not asked for
  EXPECT_THROW((void)warped.local(5, 2), std::logic_error); // no such output frame
}

} // namespace
} // namespace emotionize
