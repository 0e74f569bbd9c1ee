#include <gtest/gtest.h>

#include "emotion/measure.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::onePeriod;
using test::syntheticHumanoid;

// Only the right arm and the torso mapped, so category B is the swinging upper arm alone.
HumanoidMapping armOnly(const HumanoidMapping& full) {
  HumanoidMapping m;
  m.frame = full.frame;
  for (const Role role : {Role::hips, Role::spine, Role::chest, Role::upperChest, Role::neck,
                          Role::head, Role::rightUpperArm, Role::rightHand}) {
    m.roles[static_cast<int>(role)] = full.roles[static_cast<int>(role)];
  }
  return m;
}

TEST(Measure, KnownAmplitudesAnglesAndDuration) {
  auto h = syntheticHumanoid(20.0F);
  const int head = h.mapping.joint(Role::head);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    h.clip.local(k, head).rotation = test::aboutX(15.0F); // head bent 15 degrees forward
  }
  const ClipMeasurements m = measureClip(h.clip, armOnly(h.mapping), onePeriod(h.clip));
  EXPECT_DOUBLE_EQ(m.duration_s, 2.0);
  // A swing of ±20 degrees: the path-weighted mean distance from its centre is half of 20.
  EXPECT_NEAR(m.range_amplitude_deg[static_cast<int>(RangeCategory::B)], 10.0, 0.2);
  EXPECT_EQ(m.range_amplitude_deg[static_cast<int>(RangeCategory::A)], 0.0); // none mapped
  // The hips bob by ±2 cm: half of that on average (sampled 15 frames per bob: 2% coarse).
  EXPECT_NEAR(m.bounce_amplitude_m, 0.01, 5e-4);
  EXPECT_NEAR(m.head_pitch_deg, 15.0, 1e-3);
  EXPECT_NEAR(m.head_roll_deg, 0.0, 1e-3);
  EXPECT_NEAR(m.spine_pitch_deg, 0.0, 1e-3);
  EXPECT_GT(m.effector_speed_mps, 0.1);
}

// The mapper measures the frame in a rest pose or a first frame, which may lean (a mid-stride
// rest pose, as Blender writes a bare skeleton): the angles are still against the vertical and
// the levelled facing, so the same motion measures the same on either rig.
TEST(Measure, PostureAnglesDoNotReadALeanOfTheMappingFrame) {
  auto h = syntheticHumanoid(20.0F);
  const int head = h.mapping.joint(Role::head);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    h.clip.local(k, head).rotation = test::aboutX(15.0F);
  }
  HumanoidMapping leaning = armOnly(h.mapping);
  const glm::quat lean = glm::angleAxis(glm::radians(5.0F), leaning.frame.right) *
                         glm::angleAxis(glm::radians(3.0F), leaning.frame.forward);
  leaning.frame.up = lean * leaning.frame.up;
  leaning.frame.forward = lean * leaning.frame.forward;
  leaning.frame.right = lean * leaning.frame.right;
  const ClipMeasurements upright = measureClip(h.clip, armOnly(h.mapping), onePeriod(h.clip));
  const ClipMeasurements m = measureClip(h.clip, leaning, onePeriod(h.clip));
  EXPECT_NEAR(m.head_pitch_deg, upright.head_pitch_deg, 1e-3);
  EXPECT_NEAR(m.head_roll_deg, upright.head_roll_deg, 1e-3);
  EXPECT_NEAR(m.spine_pitch_deg, upright.spine_pitch_deg, 1e-3);
  EXPECT_NEAR(m.spine_roll_deg, upright.spine_roll_deg, 1e-3);
}

} // namespace
} // namespace emotionize
