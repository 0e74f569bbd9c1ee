// BVH input is turned to +Y up and +Z facing from the character frame the mapping measures:
// the Z-up FAIR capture stands upright in every frame, a Y-up file is left bit for bit, and a
// Y-up walk laid on its back comes back as it was.

#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "io/bvh_reader.hpp"
#include "io/bvh_writer.hpp"
#include "mapping/character_frame.hpp"
#include "mapping/joint_mapper.hpp"
#include "pipeline/upright.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

TEST(Upright, ZUpFairCaptureStandsUpAlongYInEveryFrame) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/fair1_wave_hello.bvh");
  Result<MotionFile> file =
      readBvh(test::sharedData("bvh/animated-drawings/fair1_wave_hello.bvh"), {});
  ASSERT_TRUE(file) << file.error().message();
  EXPECT_FALSE(file->up_axis_declared);
  const nlohmann::ordered_json report = turnUpright(*file, UpAxis::detect, {});
  EXPECT_EQ(report["up"], "+z");
  EXPECT_EQ(report["turned"], true);
  const Clip& clip = file->clips.front();
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping) << mapping.error().message();
  EXPECT_GT(mapping->frame.up.y, 0.95F);
  // Its rest pose faces -Y (Blender's convention) and the motion turns it round: what a viewer
  // shows, the animation, faces +Z.
  const std::optional<BodyAxes> moving = bodyAxes(RigView::firstFrame(clip), mapping->roles);
  ASSERT_TRUE(moving);
  EXPECT_GT(moving->forward.z, 0.9F) << "facing +Z";
  for (int k = 0; k < clip.frameCount(); ++k) {
    const std::vector<Transform> model = modelPose(clip, k);
    const float head = model[mapping->joint(Role::head)].translation.y;
    const float hips = model[mapping->joint(Role::hips)].translation.y;
    ASSERT_GT(head - hips, 0.2F * mapping->frame.height_m) << "frame " << k;
  }
}

TEST(Upright, YUpBvhIsLeftAsItIs) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  const auto path = test::sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  Result<MotionFile> file = readBvh(path, {});
  ASSERT_TRUE(file) << file.error().message();
  const std::vector<Transform> before = file->clips.front().frames;
  const nlohmann::ordered_json report = turnUpright(*file, UpAxis::detect, {});
  EXPECT_EQ(report["up"], "+y");
  EXPECT_EQ(report["turned"], false);
  const std::vector<Transform>& after = file->clips.front().frames;
  ASSERT_EQ(before.size(), after.size());
  EXPECT_EQ(std::memcmp(before.data(), after.data(), before.size() * sizeof(Transform)), 0);
}

// samples/walk.bvh laid on its back (Z up, facing -Y, as Blender writes) and then turned back.
class TurnedWalk : public ::testing::Test {
protected:
  void SetUp() override {
    Result<MotionFile> walk = readBvh(test::sourceDir() / "samples/walk.bvh", {});
    ASSERT_TRUE(walk) << walk.error().message();
    original_ = walk->clips.front();
    Clip lying = original_;
    const glm::quat toZUp = glm::angleAxis(glm::radians(90.0F), glm::vec3(1, 0, 0));
    for (int j = 0; j < lying.jointCount(); ++j) {
      if (lying.skeleton.parents[j] < 0) {
        for (Transform* t : {&lying.skeleton.rest[j]}) {
          t->translation = toZUp * t->translation;
          t->rotation = toZUp * t->rotation;
        }
        for (int k = 0; k < lying.frameCount(); ++k) {
          lying.local(k, j).translation = toZUp * lying.local(k, j).translation;
          lying.local(k, j).rotation = toZUp * lying.local(k, j).rotation;
        }
      }
    }
    const Result<std::vector<unsigned char>> text = encodeBvh(lying, walk->bvh.get());
    ASSERT_TRUE(text) << text.error().message();
    lyingText_.assign(text->begin(), text->end());
  }

  MotionFile lying() const {
    Result<MotionFile> file = parseBvh(lyingText_, "lying.bvh", {});
    EXPECT_TRUE(file) << file.error().message();
    return file.value();
  }

  void expectOriginal(const Clip& clip) const {
    ASSERT_EQ(clip.frames.size(), original_.frames.size());
    for (size_t i = 0; i < clip.frames.size(); ++i) {
      ASSERT_LT(glm::distance(clip.frames[i].translation, original_.frames[i].translation), 1e-4F)
          << i;
      ASSERT_LT(angleBetween(clip.frames[i].rotation, original_.frames[i].rotation), 1e-4F) << i;
    }
  }

  Clip original_;
  std::string lyingText_;
};

TEST_F(TurnedWalk, DetectionTurnsItBack) {
  MotionFile file = lying();
  const nlohmann::ordered_json report = turnUpright(file, UpAxis::detect, {});
  EXPECT_EQ(report["up"], "+z");
  EXPECT_EQ(report["forward"], "-y");
  EXPECT_EQ(report["how"], "detected");
  // -90 degrees about X: (x, y, z) -> (x, z, -y).
  EXPECT_NEAR(report["rotation_xyzw"][0].get<double>(), -std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(report["rotation_xyzw"][3].get<double>(), std::sqrt(0.5), 1e-6);
  expectOriginal(file.clips.front());
}

TEST_F(TurnedWalk, UpZSaysTheSameAndUpYLeavesItLying) {
  MotionFile file = lying();
  EXPECT_EQ(turnUpright(file, UpAxis::z, {})["how"], "--up z");
  expectOriginal(file.clips.front());
  MotionFile kept = lying();
  const std::vector<Transform> before = kept.clips.front().frames;
  EXPECT_EQ(turnUpright(kept, UpAxis::y, {})["turned"], false);
  EXPECT_EQ(std::memcmp(before.data(), kept.clips.front().frames.data(),
                        before.size() * sizeof(Transform)),
            0);
}

} // namespace
} // namespace emotionize
