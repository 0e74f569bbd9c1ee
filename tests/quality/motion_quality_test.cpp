// The motion-quality checks on synthetic clips: each artefact is built in on purpose (a lurch, a
// step in the warp's rate, a spinning straight leg, a knee and an elbow past straight, a foot
// through the floor, a sliding planted foot, a broken loop) and must be found, named and timed;
// the source itself, and the source played faster, must pass.

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "modify/speed.hpp"
#include "modify/synthetic_humanoid.hpp"
#include "quality/limits.hpp"
#include "quality/motion_quality.hpp"
#include "quality/peaks.hpp"

namespace emotionize {
namespace {

using test::aboutX;
using test::SyntheticHumanoid;
using test::syntheticHumanoid;

TimeWarp identityWarp(const Clip& clip) {
  TimeWarp warp;
  warp.output_fps = clip.fps;
  for (int k = 0; k < clip.frameCount(); ++k) {
    warp.source_frame.push_back(k);
  }
  return warp;
}

// A warp through source frames given by `frameAt(outputFrame)`, ending on the last frame.
template <typename F> TimeWarp warpOf(const Clip& clip, int outputFrames, F frameAt) {
  TimeWarp warp;
  warp.output_fps = clip.fps;
  for (int k = 0; k < outputFrames; ++k) {
    warp.source_frame.push_back(std::min(frameAt(k), clip.frameCount() - 1.0));
  }
  warp.source_frame.back() = clip.frameCount() - 1.0;
  return warp;
}

// The synthetic humanoid walking forward at 1.2 m/s (root motion), so the hips have a
// horizontal speed to compare.
SyntheticHumanoid walkingHumanoid() {
  SyntheticHumanoid h = syntheticHumanoid();
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    h.clip.local(k, hips).translation.z = 1.2F * static_cast<float>(k / h.clip.fps);
  }
  return h;
}

MotionQuality measure(const SyntheticHumanoid& h, const Clip& output, const TimeWarp& warp) {
  return measureMotionQuality(h.clip, output, warp, h.mapping, h.segmentation);
}

const JointMotion& jointOf(const MotionQuality& q, Role role) {
  const auto it = std::find_if(q.joints.begin(), q.joints.end(),
                               [&](const JointMotion& j) { return j.role == role; });
  EXPECT_NE(it, q.joints.end()) << roleName(role);
  return *it;
}

const HingeExtension& hingeOf(const MotionQuality& q, Role role) {
  const auto it = std::find_if(q.hinges.begin(), q.hinges.end(),
                               [&](const HingeExtension& h) { return h.role == role; });
  EXPECT_NE(it, q.hinges.end()) << roleName(role);
  return *it;
}

bool breached(const MotionQuality& q, QualityCheck check, const std::string& joint) {
  const std::vector<QualityBreach> breaches = qualityBreaches(q);
  return std::any_of(breaches.begin(), breaches.end(), [&](const QualityBreach& b) {
    return b.check == check && (joint == "*" || b.joint == joint);
  });
}

std::string describe(const MotionQuality& q) {
  std::string out;
  for (const QualityBreach& b : qualityBreaches(q)) {
    out += std::string(checkName(b.check)) + " " + b.joint + " at " + std::to_string(b.time_s) +
           " s: " + std::to_string(b.value) + " > " + std::to_string(b.limit) + "\n";
  }
  return out;
}

TEST(MotionQuality, TheSourceItselfPassesEveryCheck) {
  const SyntheticHumanoid h = walkingHumanoid();
  const MotionQuality q = measure(h, h.clip, identityWarp(h.clip));
  EXPECT_TRUE(qualityBreaches(q).empty()) << describe(q);
  const JointMotion& arm = jointOf(q, Role::rightUpperArm);
  EXPECT_NEAR(arm.speed.relative_peak, 1.0, 1e-9);
  EXPECT_NEAR(arm.speed.source_peak, arm.speed.output_peak, 1e-9);
  // 20 degrees * cos over one second: peak angular speed 2 pi 20 deg/s (sampled).
  EXPECT_NEAR(arm.speed.source_peak, 2.0 * 3.14159265 * 20.0, 2.0);
  ASSERT_TRUE(q.hips_horizontal_speed.has_value());
  EXPECT_NEAR(q.hips_horizontal_speed->source_mean, 1.2, 1e-3);
  EXPECT_DOUBLE_EQ(q.warp.max_jump, 0.0);
  EXPECT_DOUBLE_EQ(q.warp.min_rate, 1.0);
  EXPECT_DOUBLE_EQ(q.penetration.depth_m, 0.0);
  EXPECT_TRUE(q.source_seam.loops);
  EXPECT_EQ(q.hinges.size(), 4U);
  EXPECT_EQ(q.knees.size(), 2U);
}

// Tempo scales peak and mean alike: played 1.5x faster, no joint stands out.
TEST(MotionQuality, AUniformSpeedUpIsDividedOut) {
  const SyntheticHumanoid h = walkingHumanoid();
  const TimeWarp warp = warpOf(h.clip, 41, [](int k) { return 1.5 * k; });
  const Clip output = resampleClip(h.clip, warp);
  const MotionQuality q = measure(h, output, warp);
  EXPECT_TRUE(qualityBreaches(q).empty()) << describe(q);
  const JointMotion& arm = jointOf(q, Role::rightUpperArm);
  EXPECT_NEAR(arm.speed.output_peak / arm.speed.source_peak, 1.5, 0.05);
  EXPECT_NEAR(arm.speed.relative_peak, 1.0, 0.05);
  EXPECT_NEAR(q.hips_horizontal_speed->relative_peak, 1.0, 0.05);
  EXPECT_NEAR(q.warp.max_rate, 1.5, 1e-9);
  EXPECT_LT(q.warp.max_jump, 1e-9);
}

// A lurch: one output frame fast-forwards 8 source frames. Every moving joint and the hips
// outrun the source there, at that instant.
TEST(MotionQuality, ALurchInTheWarpIsFoundAtItsTime) {
  const SyntheticHumanoid h = walkingHumanoid();
  const TimeWarp warp = warpOf(h.clip, 54, [](int k) { return k < 20 ? k : k + 7.0; });
  const Clip output = resampleClip(h.clip, warp);
  const MotionQuality q = measure(h, output, warp);
  const JointMotion& thigh = jointOf(q, Role::leftUpperLeg);
  EXPECT_GT(thigh.speed.relative_peak, 3.0);
  EXPECT_NEAR(thigh.speed.output_peak_time_s, 19.5 / 30.0, 1e-9);
  EXPECT_TRUE(breached(q, QualityCheck::angular_speed, "leftUpperLeg")) << describe(q);
  EXPECT_TRUE(breached(q, QualityCheck::hips_speed, "hips")) << describe(q);
  EXPECT_GT(q.hips_horizontal_speed->relative_peak, 5.0);
  EXPECT_TRUE(breached(q, QualityCheck::rate_jump, "")) << describe(q);
  EXPECT_NEAR(q.warp.max_jump, 7.0, 1e-9);
}

// A step in the warp's rate (C0, not C1): 1 source frame per output frame, then 2. Speeds stay
// within bounds (the peak is 2x, the mean 1.5x the source's), but the rate jumps by 1 in one
// frame.
TEST(MotionQuality, AStepInTheWarpRateIsARateJump) {
  const SyntheticHumanoid h = walkingHumanoid();
  const TimeWarp warp =
      warpOf(h.clip, 41, [](int k) { return k < 20 ? k : 20.0 + 2.0 * (k - 20); });
  const MotionQuality q = measure(h, resampleClip(h.clip, warp), warp);
  EXPECT_NEAR(q.warp.max_jump, 1.0, 1e-9);
  EXPECT_NEAR(q.warp.max_jump_time_s, 20.0 / 30.0, 1e-9);
  EXPECT_TRUE(breached(q, QualityCheck::rate_jump, "")) << describe(q);
  EXPECT_FALSE(breached(q, QualityCheck::angular_speed, "*")) << describe(q);
}

// A straight leg spinning about its own axis: the knee's direction turns 45 degrees per frame
// (to 180 and back, frames 29..37) although the knee never bends (its direction comes from the
// shin's orientation, not from a knee offset that a straight leg does not have).
TEST(MotionQuality, AStraightLegSpinningAboutItsAxisIsAKneeTurn) {
  const SyntheticHumanoid h = syntheticHumanoid();
  Clip output = h.clip;
  const int thigh = h.mapping.joint(Role::leftUpperLeg);
  for (int k = 30; k < 37; ++k) {
    const auto degrees = 45.0F * static_cast<float>(std::min(k - 29, 37 - k));
    const glm::quat twist = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0));
    output.local(k, thigh).rotation = output.local(k, thigh).rotation * twist;
  }
  output.makeHemisphereContinuous();
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  ASSERT_EQ(q.knees.size(), 2U);
  const KneeSwivel& left = q.knees[0].side == Side::left ? q.knees[0] : q.knees[1];
  EXPECT_LT(left.source_max_turn_deg, 10.0); // the swing only
  EXPECT_NEAR(left.output_max_turn_deg, 45.0, 5.0);
  EXPECT_GE(left.output_time_s, 29.0 / 30.0 - 1e-9);
  EXPECT_LE(left.output_time_s, 36.0 / 30.0 + 1e-9);
  EXPECT_TRUE(breached(q, QualityCheck::knee_turn, "leftLowerLeg")) << describe(q);
  EXPECT_FALSE(breached(q, QualityCheck::knee_turn, "rightLowerLeg")) << describe(q);
}

// A source that spins its own leg sets the limit: the same spin in the output is no breach.
TEST(MotionQuality, AKneeTurnTheSourceHasIsNoBreach) {
  SyntheticHumanoid h = syntheticHumanoid();
  const int thigh = h.mapping.joint(Role::leftUpperLeg);
  for (int k = 30; k < 37; ++k) {
    const auto degrees = 45.0F * static_cast<float>(std::min(k - 29, 37 - k));
    h.clip.local(k, thigh).rotation =
        h.clip.local(k, thigh).rotation * glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0));
  }
  h.clip.makeHemisphereContinuous();
  const MotionQuality q = measure(h, h.clip, identityWarp(h.clip));
  EXPECT_GT(q.knees[0].source_max_turn_deg, 40.0);
  EXPECT_FALSE(breached(q, QualityCheck::knee_turn, "*")) << describe(q);
}

// The knee's shin kicked forward (past straight) by 15 degrees and the elbow's forearm bent
// back by 15: both beyond straight by 15; a knee bent further the normal way is not.
TEST(MotionQuality, HingesPastStraightAreHyperextension) {
  const SyntheticHumanoid h = syntheticHumanoid();
  Clip output = h.clip;
  const int leftShin = h.mapping.joint(Role::leftLowerLeg);
  const int rightShin = h.mapping.joint(Role::rightLowerLeg);
  const int forearm = h.mapping.joint(Role::rightLowerArm);
  for (int k = 10; k < 20; ++k) {
    output.local(k, leftShin).rotation = aboutX(-15.0F); // shin forward: past straight
    output.local(k, rightShin).rotation = aboutX(40.0F); // shin back: a normal bend
    output.local(k, forearm).rotation = aboutX(15.0F);   // forearm back: past straight
  }
  output.makeHemisphereContinuous();
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  EXPECT_NEAR(hingeOf(q, Role::leftLowerLeg).beyond_deg, 15.0, 0.1);
  EXPECT_NEAR(hingeOf(q, Role::leftLowerLeg).output_min_deg, -15.0, 0.1);
  EXPECT_NEAR(hingeOf(q, Role::rightLowerLeg).beyond_deg, 0.0, 1e-6);
  EXPECT_NEAR(hingeOf(q, Role::rightLowerLeg).output_max_deg, 40.0, 0.1);
  // The source's elbow bends 0..20 degrees forward.
  EXPECT_NEAR(hingeOf(q, Role::rightLowerArm).source_min_deg, 0.0, 0.1);
  EXPECT_NEAR(hingeOf(q, Role::rightLowerArm).source_max_deg, 20.0, 0.1);
  EXPECT_NEAR(hingeOf(q, Role::rightLowerArm).beyond_deg, 15.0, 0.1);
  EXPECT_TRUE(breached(q, QualityCheck::hinge, "leftLowerLeg")) << describe(q);
  EXPECT_TRUE(breached(q, QualityCheck::hinge, "rightLowerArm")) << describe(q);
  EXPECT_FALSE(breached(q, QualityCheck::hinge, "rightLowerLeg")) << describe(q);
}

// A source that itself straightens a hinge past straight allows as much in the output.
TEST(MotionQuality, AHingeMayGoAsFarAsTheSourceDoes) {
  SyntheticHumanoid h = syntheticHumanoid();
  const int forearm = h.mapping.joint(Role::rightLowerArm);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    const auto phase = static_cast<float>(2.0 * 3.14159265 * k / 30.0);
    h.clip.local(k, forearm).rotation = aboutX(-20.0F - 30.0F * std::cos(phase)); // -50..+10
  }
  h.clip.makeHemisphereContinuous();
  Clip output = h.clip;
  output.local(30, forearm).rotation = aboutX(13.0F); // 3 beyond the source's -10
  output.makeHemisphereContinuous();
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  const HingeExtension& elbow = hingeOf(q, Role::rightLowerArm);
  EXPECT_NEAR(elbow.source_min_deg, -10.0, 0.1);
  EXPECT_NEAR(elbow.beyond_deg, 3.0, 0.1);
  EXPECT_FALSE(breached(q, QualityCheck::hinge, "rightLowerArm")) << describe(q);
}

// The whole body 5 cm lower: each foot and toe joint goes 5 cm below its own lowest source
// height.
TEST(MotionQuality, AFootThroughTheFloorIsPenetration) {
  const SyntheticHumanoid h = syntheticHumanoid();
  Clip output = h.clip;
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 40; k < 45; ++k) {
    output.local(k, hips).translation.y -= 0.05F;
  }
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  EXPECT_GT(q.penetration.depth_m, 0.02);
  EXPECT_LE(q.penetration.depth_m, 0.05 + 1e-5);
  EXPECT_GE(q.penetration.time_s, 40.0 / 30.0 - 1e-9);
  EXPECT_LE(q.penetration.time_s, 44.0 / 30.0 + 1e-9);
  EXPECT_TRUE(breached(q, QualityCheck::penetration, "*")) << describe(q);
  // 0.5 cm is not a breach.
  for (int k = 40; k < 45; ++k) {
    output.local(k, hips).translation.y += 0.045F;
  }
  EXPECT_FALSE(breached(measure(h, output, identityWarp(h.clip)), QualityCheck::penetration, "*"));
}

// A standing figure with the left foot planted over frames 10..20; the output drags the whole
// body 1 cm per frame sideways during the contact: the foot slides 10 cm, the source not at all.
TEST(MotionQuality, APlantedFootThatSlidesIsSlide) {
  SyntheticHumanoid h = syntheticHumanoid(0.0F);
  h.segmentation.contacts.push_back({Side::left, 10, 20});
  h.segmentation.contacts.push_back({Side::right, 30, 50});
  Clip output = h.clip;
  const int hips = h.mapping.joint(Role::hips);
  for (int k = 10; k < output.frameCount(); ++k) {
    output.local(k, hips).translation.x += 0.01F * static_cast<float>(std::min(k, 20) - 10);
  }
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  EXPECT_EQ(q.slide.contacts, 2);
  EXPECT_EQ(q.slide.side, Side::left);
  EXPECT_EQ(q.slide.source_start_frame, 10);
  EXPECT_NEAR(q.slide.output_m, 0.10, 1e-4);
  EXPECT_NEAR(q.slide.source_m, 0.0, 1e-5);
  EXPECT_NEAR(q.slide.output_start_s, 10.0 / 30.0, 1e-9);
  EXPECT_TRUE(breached(q, QualityCheck::slide, "leftFoot")) << describe(q);
  EXPECT_FALSE(breached(measure(h, h.clip, identityWarp(h.clip)), QualityCheck::slide, "*"));
}

// The synthetic walk is a loop (frame 60 repeats frame 0); an output whose last frames lift the
// left thigh by 30 degrees has a seam the source does not.
TEST(MotionQuality, ALoopThatComesBackWithASeamIsFound) {
  const SyntheticHumanoid h = walkingHumanoid();
  Clip output = h.clip;
  const int thigh = h.mapping.joint(Role::leftUpperLeg);
  for (int k = 55; k < output.frameCount(); ++k) {
    output.local(k, thigh).rotation = aboutX(-20.0F - 6.0F * static_cast<float>(k - 55));
  }
  output.makeHemisphereContinuous();
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  EXPECT_TRUE(q.source_seam.loops);
  EXPECT_LT(q.source_seam.seam_m, 1e-4);
  EXPECT_GT(q.output_seam.seam_m, 0.1);
  EXPECT_FALSE(q.output_seam.loops);
  EXPECT_NEAR(q.output_seam.end_time_s, 2.0, 1e-9);
  EXPECT_TRUE(breached(q, QualityCheck::loop_seam, "*")) << describe(q);
}

TEST(LoopSeam, ACycleLoopsWithOrWithoutItsRepeatedLastFrameAndRootTravel) {
  const SyntheticHumanoid h = walkingHumanoid(); // 1.2 m of root travel over the clip
  const LoopSeam closed = measureLoopSeam(h.clip, h.mapping);
  EXPECT_TRUE(closed.loops);
  EXPECT_FALSE(closed.open);
  EXPECT_LT(closed.seam_m, 1e-4);
  // The cycle from frame 8 (mid-swing) on, ending on frame 7: the last frame is the one before
  // the first, 7 cm of toe travel away from it; the extrapolated next pose is the first.
  Clip open = h.clip;
  const auto joints = static_cast<size_t>(h.clip.jointCount());
  open.frames.clear();
  for (const auto& [from, to] : {std::pair{8, 60}, std::pair{1, 7}}) {
    open.frames.insert(open.frames.end(), h.clip.frames.begin() + from * joints,
                       h.clip.frames.begin() + (to + 1) * joints);
  }
  const LoopSeam openSeam = measureLoopSeam(open, h.mapping);
  EXPECT_TRUE(openSeam.loops);
  EXPECT_TRUE(openSeam.open);
  EXPECT_LT(openSeam.seam_m, 0.01); // the curvature of one frame
  // Frames 0..44: three quarters of a cycle, the arm at the other extreme.
  Clip cut = h.clip;
  cut.frames.resize(static_cast<size_t>(46 * cut.jointCount()));
  const LoopSeam cutSeam = measureLoopSeam(cut, h.mapping);
  EXPECT_FALSE(cutSeam.loops);
  EXPECT_GT(cutSeam.seam_m, 0.1);
}

// A clip whose last frame jumps is not an open loop: the extrapolated pose jumps further.
TEST(LoopSeam, ALastFrameThatJumpsIsNoLoop) {
  SyntheticHumanoid h = walkingHumanoid();
  const int thigh = h.mapping.joint(Role::leftUpperLeg);
  h.clip.local(60, thigh).rotation = aboutX(-50.0F); // the source has -20 there
  h.clip.makeHemisphereContinuous();
  const LoopSeam seam = measureLoopSeam(h.clip, h.mapping);
  EXPECT_FALSE(seam.loops);
  EXPECT_EQ(seam.worst_role, Role::leftToes);
  EXPECT_GT(seam.seam_m, 0.2);
}

// A joint that hardly moves in the source is judged against the floor (30 deg/s), not against
// its own near-zero peak.
TEST(MotionQuality, AStillJointIsJudgedAgainstTheFloor) {
  const SyntheticHumanoid h = syntheticHumanoid();
  Clip output = h.clip;
  const int head = h.mapping.joint(Role::head);
  for (int k = 0; k < output.frameCount(); ++k) {
    output.local(k, head).rotation = aboutX(static_cast<float>(k % 2)); // 1 degree of jitter
  }
  const MotionQuality q = measure(h, output, identityWarp(h.clip));
  EXPECT_NEAR(jointOf(q, Role::head).speed.output_peak, 30.0, 0.1);
  EXPECT_NEAR(jointOf(q, Role::head).speed.relative_peak, 1.0, 0.01);
  EXPECT_FALSE(breached(q, QualityCheck::angular_speed, "head")) << describe(q);
}

// Rates are taken over 1/30 s whatever the frame rate: the same motion at 120 fps measures the
// same speeds, accelerations and knee turns as at 30 fps.
TEST(MotionQuality, RatesDoNotDependOnTheFrameRate) {
  const SyntheticHumanoid h = walkingHumanoid();
  EXPECT_EQ(analysisStep(30.0), 1);
  EXPECT_EQ(analysisStep(24.0), 1);
  EXPECT_EQ(analysisStep(60.0), 2);
  EXPECT_EQ(analysisStep(120.0), 4);
  TimeWarp dense;
  dense.output_fps = 120.0;
  for (int k = 0; k <= 240; ++k) {
    dense.source_frame.push_back(k / 4.0);
  }
  const Clip output = resampleClip(h.clip, dense);
  const MotionQuality q = measure(h, output, dense);
  const JointMotion& arm = jointOf(q, Role::rightUpperArm);
  EXPECT_NEAR(arm.speed.output_peak / arm.speed.source_peak, 1.0, 0.02);
  EXPECT_NEAR(arm.acceleration.output_peak / arm.acceleration.source_peak, 1.0, 0.1);
  EXPECT_NEAR(q.knees[0].output_max_turn_deg, q.knees[0].source_max_turn_deg, 0.5);
  EXPECT_NEAR(q.warp.max_rate, 1.0, 1e-9);
  EXPECT_TRUE(qualityBreaches(q).empty()) << describe(q);
}

} // namespace
} // namespace emotionize
