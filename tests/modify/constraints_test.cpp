#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "emotion/library.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/bvh_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "modify/foot_drift.hpp"
#include "modify/hinge_limits.hpp"
#include "segment/segmenter.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

constexpr float kThigh = 0.43F;
constexpr float kShin = 0.43F;
constexpr float kAnkleHeight = 0.08F;
constexpr float kHipHeight = 0.90F;
constexpr float kSpeed = 1.0F;      // m/s along +Z
constexpr double kGaitPeriod = 1.0; // s; each foot is planted for the first 60 %
constexpr double kFps = 30.0;

struct Walker {
  Clip clip;
  HumanoidMapping mapping;
  Segmentation segmentation;
};

// A sagittal walker along +Z (+Y up, the character's left is +X). Both legs are solved by
// planar law-of-cosines IK here (independently of the solver under test): during stance the
// ankle stays exactly on its footprint, during swing it travels to the next one.
void solveSagittalLeg(Clip& clip, int frame, int thigh, const glm::vec3& hipJoint,
                      const glm::vec3& ankle) {
  const float dy = ankle.y - hipJoint.y;
  const float dz = ankle.z - hipJoint.z;
  const float d = std::sqrt(dy * dy + dz * dz);
  // Rotating (0, -1, 0) about +X by t gives (0, -cos t, -sin t).
  const float lineAngle = std::atan2(-dz, -dy);
  const float atHip = std::acos((kThigh * kThigh + d * d - kShin * kShin) / (2.0F * kThigh * d));
  const float atKnee =
      std::acos((kThigh * kThigh + kShin * kShin - d * d) / (2.0F * kThigh * kShin));
  const float thighAngle = lineAngle - atHip; // knee forward
  const float shinAngle = glm::pi<float>() - atKnee;
  const glm::vec3 x{1.0F, 0.0F, 0.0F};
  clip.local(frame, thigh).rotation = glm::angleAxis(thighAngle, x);
  clip.local(frame, thigh + 1).rotation = glm::angleAxis(shinAngle, x);
  clip.local(frame, thigh + 2).rotation = glm::angleAxis(-(thighAngle + shinAngle), x); // flat
}

Walker makeWalker(double seconds = 2.0) {
  Walker w;
  Skeleton& s = w.clip.skeleton;
  const int hips = s.add("hips", -1, Transform{{0.0F, kHipHeight, 0.0F}});
  const int spine = s.add("spine", hips, Transform{{0.0F, 0.12F, 0.0F}});
  const int head = s.add("head", spine, Transform{{0.0F, 0.45F, 0.0F}});
  const int arm = s.add("l_upper_arm", spine, Transform{{0.18F, 0.35F, 0.0F}});
  const int forearm = s.add("l_forearm", arm, Transform{{0.0F, -0.28F, 0.0F}});
  const int hand = s.add("l_hand", forearm, Transform{{0.0F, -0.26F, 0.0F}});
  int thighs[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const float x = side == 0 ? 0.1F : -0.1F;
    const std::string p = side == 0 ? "l_" : "r_";
    thighs[side] = s.add(p + "thigh", hips, Transform{{x, -0.05F, 0.0F}});
    const int shin = s.add(p + "shin", thighs[side], Transform{{0.0F, -kThigh, 0.0F}});
    const int foot = s.add(p + "foot", shin, Transform{{0.0F, -kShin, 0.0F}});
    s.add(p + "toes", foot, Transform{{0.0F, -0.06F, 0.12F}});
  }
  w.clip.fps = kFps;
  w.clip.resizeFrames(static_cast<int>(std::lround(seconds * kFps)) + 1);

  const auto footAt = [](double t, double phaseOffset, float x) {
    const double local = t / kGaitPeriod + phaseOffset; // in gait cycles
    const double cycle = std::floor(local);
    const double phase = local - cycle;
    // Planted at mid-stance under the hip: t_mid = (cycle + 0.3 - phaseOffset) * period.
    const auto plant = [&](double c) {
      return static_cast<float>(kSpeed * (c + 0.3 - phaseOffset) * kGaitPeriod);
    };
    if (phase < 0.6) {
      return glm::vec3(x, kAnkleHeight, plant(cycle));
    }
    const auto s01 = static_cast<float>((phase - 0.6) / 0.4);
    const float blend = s01 * s01 * (3.0F - 2.0F * s01);
    return glm::vec3(x, kAnkleHeight + 0.08F * std::sin(glm::pi<float>() * s01),
                     plant(cycle) + blend * (plant(cycle + 1.0) - plant(cycle)));
  };

  for (int k = 0; k < w.clip.frameCount(); ++k) {
    const double t = k / kFps;
    const glm::vec3 hip{0.0F, kHipHeight, static_cast<float>(kSpeed * t)};
    w.clip.local(k, hips).translation = hip;
    w.clip.local(k, spine).rotation =
        glm::angleAxis(0.05F * std::sin(static_cast<float>(6.28 * t)), glm::vec3(0, 1, 0));
    w.clip.local(k, arm).rotation =
        glm::angleAxis(0.3F * std::sin(static_cast<float>(6.28 * t)), glm::vec3(1, 0, 0));
    w.clip.local(k, forearm).rotation = glm::angleAxis(-0.4F, glm::vec3(1, 0, 0));
    for (int side = 0; side < 2; ++side) {
      const float x = side == 0 ? 0.1F : -0.1F;
      solveSagittalLeg(w.clip, k, thighs[side], hip + glm::vec3(x, -0.05F, 0.0F),
                       footAt(t, side == 0 ? 0.0 : 0.5, x));
    }
  }
  w.clip.makeHemisphereContinuous();

  auto& roles = w.mapping.roles;
  const auto assign = [&](Role role, int joint) {
    roles[static_cast<int>(role)] = {joint, MatchSource::user};
  };
  assign(Role::hips, hips);
  assign(Role::spine, spine);
  assign(Role::head, head);
  assign(Role::leftUpperArm, arm);
  assign(Role::leftLowerArm, forearm);
  assign(Role::leftHand, hand);
  const Role legRoles[2][4] = {
      {Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot, Role::leftToes},
      {Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot, Role::rightToes}};
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < 4; ++i) {
      assign(legRoles[side][i], thighs[side] + i);
    }
  }

  // Contacts: the stance phases, one frame inside each edge (as a segmenter would find them).
  for (int side = 0; side < 2; ++side) {
    const double offset = side == 0 ? 0.0 : 0.5;
    for (int cycle = -1; cycle <= static_cast<int>(seconds / kGaitPeriod); ++cycle) {
      const double start = (cycle - offset) * kGaitPeriod;
      const int first = std::max(0, static_cast<int>(std::ceil(start * kFps)) + 1);
      const int last =
          std::min(w.clip.frameCount() - 1,
                   static_cast<int>(std::floor((start + 0.6 * kGaitPeriod) * kFps)) - 1);
      if (last - first >= 3) {
        w.segmentation.contacts.push_back({side == 0 ? Side::left : Side::right, first, last});
      }
    }
  }
  return w;
}

// What a range/posture modifier does to legs and spine: thighs turned out of place, knees
// bent differently, the spine leaning, the pelvis bouncing higher.
Clip perturb(const Clip& clip, float hipLift = 0.0F) {
  Clip out = clip;
  for (int k = 0; k < out.frameCount(); ++k) {
    const float wave = std::sin(static_cast<float>(k) * 0.21F);
    for (const char* name : {"l_thigh", "r_thigh"}) {
      Transform& t = out.local(k, out.skeleton.find(name));
      t.rotation = glm::normalize(t.rotation * glm::angleAxis(0.15F * wave, glm::vec3(1, 0, 0)) *
                                  glm::angleAxis(0.06F, glm::vec3(0, 0, 1)));
    }
    Transform& shin = out.local(k, out.skeleton.find("l_shin"));
    shin.rotation = glm::normalize(shin.rotation * glm::angleAxis(0.1F, glm::vec3(1, 0, 0)));
    // Feet stay level as in the source, so only the ankles move.
    const std::vector<Transform> sourceModel = modelPose(clip, k);
    const std::vector<Transform> model = modelPose(out, k);
    for (const char* name : {"l_foot", "r_foot"}) {
      const int foot = out.skeleton.find(name);
      out.local(k, foot).rotation = glm::normalize(
          glm::inverse(model[out.skeleton.parents[foot]].rotation) * sourceModel[foot].rotation);
    }
    Transform& spine = out.local(k, out.skeleton.find("spine"));
    spine.rotation = glm::normalize(spine.rotation * glm::angleAxis(0.2F, glm::vec3(1, 0, 0)));
    out.local(k, out.skeleton.find("hips")).translation.y += hipLift * (0.5F + 0.5F * wave);
  }
  out.makeHemisphereContinuous();
  return out;
}

TimeWarp identityWarp(const Clip& clip) {
  TimeWarp warp;
  warp.output_fps = clip.fps;
  for (int k = 0; k < clip.frameCount(); ++k) {
    warp.source_frame.push_back(k);
  }
  return warp;
}

// The output foot vs the time-warped source foot at every output frame of every contact.
float maxContactError(const Walker& w, const Clip& output, const TimeWarp& warp) {
  float worst = 0.0F;
  std::vector<Transform> sourcePose;
  std::vector<Transform> sourceModel;
  for (const FootContact& c : w.segmentation.contacts) {
    const int foot = w.mapping.joint(c.side == Side::left ? Role::leftFoot : Role::rightFoot);
    for (int k = 0; k < output.frameCount(); ++k) {
      if (warp.source_frame[k] < c.start_frame || warp.source_frame[k] > c.end_frame) {
        continue;
      }
      sampleLocalPose(w.clip, warp.source_frame[k], sourcePose);
      localToModel(w.clip.skeleton, sourcePose, sourceModel);
      worst = std::max(worst, glm::length(modelPose(output, k)[foot].translation -
                                          sourceModel[foot].translation));
    }
  }
  return worst;
}

TEST(Constraints, SyntheticWalkerIsPlantedInTheSource) {
  const Walker w = makeWalker();
  ASSERT_GE(w.segmentation.contacts.size(), 4U);
  for (const FootContact& c : w.segmentation.contacts) {
    const int foot = w.mapping.joint(c.side == Side::left ? Role::leftFoot : Role::rightFoot);
    EXPECT_LT(
        horizontalDrift(jointTrack(w.clip, foot, c.start_frame, c.end_frame), w.mapping.frame.up),
        1e-4F);
  }
}

TEST(Constraints, PerturbedLegsReturnToThePlantedFoot) {
  const Walker w = makeWalker();
  Clip output = perturb(w.clip);
  const TimeWarp warp = identityWarp(output);
  ASSERT_GT(maxContactError(w, output, warp), 0.02F); // the perturbation makes feet slide
  const ConstraintResult result =
      applyConstraints(output, w.clip, warp, w.mapping, w.segmentation, {});
  EXPECT_LT(maxContactError(w, output, warp), 1e-3F);
  EXPECT_FALSE(output.validate().has_value());
  ASSERT_EQ(result.contacts.size(), w.segmentation.contacts.size());
  for (const ContactOutcome& contact : result.contacts) {
    ASSERT_TRUE(contact.held.has_value()) << *contact.not_held;
    EXPECT_LT(contact.held->drift.after, 0.1);
    EXPECT_GT(contact.held->drift.before, 1.0);
    EXPECT_GT(contact.held->max_correction_deg, 1.0);
    EXPECT_LT(contact.held->max_target_error_mm, 1.0);
  }
}

TEST(Constraints, JointsAboveTheHipsAreUnchanged) {
  const Walker w = makeWalker();
  const Clip before = perturb(w.clip, 0.05F);
  Clip output = before;
  applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, {});
  const int hips = w.mapping.joint(Role::hips);
  for (int k = 0; k < output.frameCount(); ++k) {
    for (const char* name : {"spine", "head", "l_upper_arm", "l_forearm", "l_hand"}) {
      const int j = output.skeleton.find(name);
      EXPECT_EQ(output.local(k, j).rotation, before.local(k, j).rotation) << name << " frame " << k;
      EXPECT_EQ(output.local(k, j).translation, before.local(k, j).translation);
    }
    EXPECT_EQ(output.local(k, hips).rotation, before.local(k, hips).rotation);
    // Here the pelvis only drops (no knee folds past its hinge): root motion is untouched.
    EXPECT_FLOAT_EQ(output.local(k, hips).translation.x, before.local(k, hips).translation.x);
    EXPECT_FLOAT_EQ(output.local(k, hips).translation.z, before.local(k, hips).translation.z);
    EXPECT_LE(output.local(k, hips).translation.y, before.local(k, hips).translation.y + 1e-6F);
  }
}

TEST(Constraints, PelvisDropsWhenAPlantedLegCannotReach) {
  const Walker w = makeWalker();
  Clip output = perturb(w.clip, 0.12F); // 12 cm higher: the stance legs cannot reach
  const Clip before = output;
  const TimeWarp warp = identityWarp(output);
  const ConstraintResult result =
      applyConstraints(output, w.clip, warp, w.mapping, w.segmentation, {});
  EXPECT_LT(maxContactError(w, output, warp), 1e-3F);
  double maxDrop = 0.0;
  for (const ContactOutcome& contact : result.contacts) {
    ASSERT_TRUE(contact.held.has_value());
    maxDrop = std::max(maxDrop, contact.held->pelvis_lowered_cm);
  }
  EXPECT_GT(maxDrop, 2.0);
}

// A standing left leg (knee bent 12 degrees, foot planted throughout) whose pelvis a modifier
// moves steadily up by `rise` metres (down for a negative rise) over 30 frames. Returns the
// left knee's flexion, degrees, at every output frame.
std::vector<float> kneeUnderMovingPelvis(float rise) {
  Walker w;
  Skeleton& s = w.clip.skeleton;
  const int hips = s.add("hips", -1, Transform{{0.0F, 0.0F, 0.0F}});
  const int thigh = s.add("l_thigh", hips, Transform{{0.1F, -0.05F, 0.0F}});
  const int shin = s.add("l_shin", thigh, Transform{{0.0F, -kThigh, 0.0F}});
  const int foot = s.add("l_foot", shin, Transform{{0.0F, -kShin, 0.0F}});
  const float bend = glm::radians(12.0F);
  const float hipHeight = kAnkleHeight + 0.05F + 2.0F * kThigh * std::cos(0.5F * bend);
  w.clip.fps = kFps;
  w.clip.resizeFrames(31);
  for (int k = 0; k < w.clip.frameCount(); ++k) {
    w.clip.local(k, hips).translation = {0.0F, hipHeight, 0.0F};
    w.clip.local(k, thigh).rotation = glm::angleAxis(-0.5F * bend, glm::vec3(1, 0, 0));
    w.clip.local(k, shin).rotation = glm::angleAxis(bend, glm::vec3(1, 0, 0));
    w.clip.local(k, foot).rotation = glm::angleAxis(-0.5F * bend, glm::vec3(1, 0, 0));
  }
  const auto assign = [&](Role role, int joint) {
    w.mapping.roles[static_cast<int>(role)] = {joint, MatchSource::user};
  };
  assign(Role::hips, hips);
  assign(Role::leftUpperLeg, thigh);
  assign(Role::leftLowerLeg, shin);
  assign(Role::leftFoot, foot);
  w.segmentation.contacts.push_back({Side::left, 0, w.clip.frameCount() - 1});
  Clip output = w.clip;
  for (int k = 0; k < output.frameCount(); ++k) {
    output.local(k, hips).translation.y += rise * static_cast<float>(k) / 30.0F;
  }
  applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, {});
  std::vector<float> flexion;
  for (int k = 0; k < output.frameCount(); ++k) {
    const std::vector<Transform> model = modelPose(output, k);
    EXPECT_LT(glm::length(model[foot].translation - modelPose(w.clip, k)[foot].translation), 1e-3F);
    flexion.push_back(
        glm::degrees(hingeFlexion(model[thigh].translation, model[shin].translation,
                                  model[foot].translation, glm::vec3(1.0F, 0.0F, 0.0F))));
  }
  return flexion;
}

// Raised by 4 cm: past what the leg can reach, so it straightens and the pelvis is lowered
// where it cannot.
TEST(Constraints, ALegPushedPastItsReachStraightensSoftly) {
  const std::vector<float> flexion = kneeUnderMovingPelvis(0.04F);
  // The knee straightens (never past straight, never more bent than the source's 12 degrees) ...
  EXPECT_LT(flexion.back(), 6.0F);
  float fastest = 0.0F;
  float largestChange = 0.0F;
  for (size_t k = 1; k < flexion.size(); ++k) {
    EXPECT_GE(flexion[k], 0.0F);
    EXPECT_LE(flexion[k], 12.0F + 1e-2F);
    const float rate = flexion[k - 1] - flexion[k];
    fastest = std::max(fastest, std::abs(rate));
    if (k >= 2) {
      largestChange = std::max(largestChange, std::abs(rate - (flexion[k - 2] - flexion[k - 1])));
    }
  }
  // ... and eases onto its reach: no frame stops it abruptly (a hard stop at full reach changes
  // its speed by all of it in one frame).
  EXPECT_GT(fastest, 0.3F);
  EXPECT_LT(largestChange, 0.5F * fastest);
}

// Lowered by 70 cm: the planted leg would have to fold its knee to 159 degrees; the pelvis is
// raised instead so it folds no further than its hinge allows (150 degrees here).
TEST(Constraints, APlantedKneeFoldsNoFurtherThanItsHingeAllows) {
  const std::vector<float> flexion = kneeUnderMovingPelvis(-0.7F);
  EXPECT_GT(*std::max_element(flexion.begin(), flexion.end()), 140.0F);
  for (const float f : flexion) {
    EXPECT_LE(f, 150.0F + 1e-2F);
  }
}

TEST(Constraints, BlendingInAndOutHasNoPops) {
  const Walker w = makeWalker();
  const Clip before = perturb(w.clip);
  Clip output = before;
  applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, {});
  // The correction (output vs modified input) of each thigh changes smoothly from frame to
  // frame: no step is more than half of the largest correction (a hold switched on in one
  // frame would step by all of it).
  for (const char* name : {"l_thigh", "r_thigh", "l_shin"}) {
    const int j = output.skeleton.find(name);
    float largest = 0.0F;
    float largestStep = 0.0F;
    float previous = 0.0F;
    for (int k = 0; k < output.frameCount(); ++k) {
      const float correction =
          angleBetween(output.local(k, j).rotation, before.local(k, j).rotation);
      largest = std::max(largest, correction);
      if (k > 0) {
        largestStep = std::max(largestStep, std::abs(correction - previous));
      }
      previous = correction;
    }
    EXPECT_GT(largest, glm::radians(3.0F)) << name;
    EXPECT_LT(largestStep, 0.5F * largest) << name;
  }
}

TEST(Constraints, NoFootBelowTheSourceFloor) {
  const Walker w = makeWalker();
  Clip output = perturb(w.clip);
  // Push the swing legs down through the floor: the hips drop 6 cm everywhere.
  for (int k = 0; k < output.frameCount(); ++k) {
    output.local(k, w.mapping.joint(Role::hips)).translation.y -= 0.06F;
  }
  applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, {});
  const int joints = output.jointCount();
  const std::vector<glm::vec3> source = modelPositions(w.clip);
  const std::vector<glm::vec3> result = modelPositions(output);
  for (const char* name : {"l_foot", "r_foot", "l_toes", "r_toes"}) {
    const int j = output.skeleton.find(name);
    float floor = 1e9F;
    for (int k = 0; k < w.clip.frameCount(); ++k) {
      floor = std::min(floor, source[static_cast<size_t>(k) * joints + j].y);
    }
    for (int k = 0; k < output.frameCount(); ++k) {
      EXPECT_GE(result[static_cast<size_t>(k) * joints + j].y, floor - 2e-4F) << name << " " << k;
    }
  }
}

TEST(Constraints, SlowerWarpKeepsFeetPlantedAndCoversTheSameGround) {
  const Walker w = makeWalker();
  // Half speed: every output frame shows half a source frame more.
  TimeWarp warp;
  warp.output_fps = kFps;
  for (int k = 0; k <= 2 * (w.clip.frameCount() - 1); ++k) {
    warp.source_frame.push_back(0.5 * k);
  }
  const Clip modified = perturb(w.clip);
  Clip output = modified;
  output.resizeFrames(warp.outputFrameCount());
  std::vector<Transform> pose;
  for (int k = 0; k < output.frameCount(); ++k) {
    sampleLocalPose(modified, warp.source_frame[k], pose);
    std::copy(pose.begin(), pose.end(),
              output.frames.begin() + static_cast<std::ptrdiff_t>(k) * output.jointCount());
  }
  const ConstraintResult result =
      applyConstraints(output, w.clip, warp, w.mapping, w.segmentation, {});
  EXPECT_LT(maxContactError(w, output, warp), 1e-3F);
  ASSERT_FALSE(result.contacts.empty());
  const ContactOutcome& contact = result.contacts[0];
  ASSERT_TRUE(contact.held.has_value());
  EXPECT_EQ(contact.held->output_first, 2 * contact.source_first);
  ASSERT_TRUE(result.hips_path.has_value());
  EXPECT_NEAR(result.hips_path->output, result.hips_path->source, 1e-3);
  EXPECT_LT(result.mean_drift.after, result.mean_drift.source + 0.1);
}

TEST(Constraints, EffectorTargetHoldsTheHandAtItsMoment) {
  const Walker w = makeWalker();
  Clip output = perturb(w.clip);
  // The arm modifier: the upper arm lifted by 25 degrees throughout.
  const int arm = output.skeleton.find("l_upper_arm");
  for (int k = 0; k < output.frameCount(); ++k) {
    Transform& t = output.local(k, arm);
    t.rotation = glm::normalize(t.rotation * glm::angleAxis(0.45F, glm::vec3(0, 0, 1)));
  }
  const std::vector<EffectorTarget> targets = {{Role::leftHand, 1.0, true, true},
                                               {Role::head, 1.0, true, false},
                                               {Role::leftHand, 99.0, true, false}};
  const ConstraintResult result =
      applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, targets);
  const std::vector<TargetOutcome>& held = result.effector_targets;
  ASSERT_EQ(held.size(), 3U);
  ASSERT_TRUE(held[0].held.has_value()) << *held[0].skipped;
  EXPECT_EQ(held[0].held->output_frame, 30);
  EXPECT_GT(held[0].held->errors.position_before_cm, 5.0);
  EXPECT_LT(held[0].held->errors.position_after_cm, 0.1);
  EXPECT_LT(held[0].held->errors.orientation_after_deg, 0.1);
  const int hand = w.mapping.joint(Role::leftHand);
  EXPECT_LT(glm::length(modelPose(output, 30)[hand].translation -
                        modelPose(w.clip, 30)[hand].translation),
            1e-3F);
  EXPECT_TRUE(held[1].skipped && !held[1].held);
  EXPECT_TRUE(held[2].skipped && !held[2].held);
}

TEST(Constraints, MismatchedWarpIsReportedAndChangesNothing) {
  const Walker w = makeWalker();
  const Clip before = perturb(w.clip);
  Clip output = before;
  output.resizeFrames(output.frameCount() + 5);
  const Clip resized = output;
  TimeWarp warp = identityWarp(w.clip); // one entry short per extra frame
  const ConstraintResult result =
      applyConstraints(output, w.clip, warp, w.mapping, w.segmentation, {});
  ASSERT_TRUE(result.skipped.has_value());
  EXPECT_NE(result.skipped->find("time warp"), std::string::npos);
  EXPECT_EQ(output.frames.size(), resized.frames.size());
  EXPECT_EQ(output.local(3, 7).rotation, resized.local(3, 7).rotation);
}

// Every shared walk and run with every shipped emotion: the planted feet drift no more than in
// the source (mean within 0.5 cm, each contact within 2 cm), where without the pass they slide
// by centimetres. Prints one table row per clip and emotion (docs/constraints.md).
class SharedLocomotion : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedLocomotion, PlantedFeetDriftNoMoreThanInTheSource) {
  const std::string relative = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(relative);
  const Result<MotionFile> file = readBvh(test::sharedData(relative), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Result<PreparedClip> prepared =
      prepareClip(file->clips.front(), MappingOverrides{}, SegmentOptions{});
  ASSERT_TRUE(prepared.ok()) << prepared.error().message();
  const Clip& source = prepared->clip();
  const HumanoidMapping& mapping = prepared->mapping();
  const Segmentation& segmentation = prepared->segmentation();
  ASSERT_FALSE(segmentation.contacts.empty()) << relative;
  for (const char* emotion : {"angry", "sad", "happy"}) {
    const Result<EmotionProfile> profile = loadEmotion(emotion);
    ASSERT_TRUE(profile.ok()) << profile.error().message();
    Result<EmotionResult> emotional = applyEmotion(*prepared, *profile, {});
    ASSERT_TRUE(emotional.ok()) << emotional.error().message();
    const Clip before = emotional->clip;
    const ConstraintResult result = applyConstraints(emotional->clip, source, emotional->warp,
                                                     mapping, segmentation, {}, emotional->stride);
    const Clip& output = emotional->clip;
    EXPECT_FALSE(output.validate().has_value()) << *output.validate();
    // Everything but the legs keeps its local transform; the hips joint only drops here.
    std::vector<bool> leg(static_cast<size_t>(source.jointCount()), false);
    for (const Role role :
         {Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot, Role::leftToes,
          Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot, Role::rightToes, Role::hips}) {
      if (mapping.has(role)) {
        leg[mapping.joint(role)] = true;
      }
    }
    size_t changed = 0;
    for (int k = 0; k < output.frameCount(); ++k) {
      for (int j = 0; j < output.jointCount(); ++j) {
        changed += !leg[j] && !(output.local(k, j).rotation == before.local(k, j).rotation &&
                                output.local(k, j).translation == before.local(k, j).translation);
      }
    }
    EXPECT_EQ(changed, 0U) << relative << " " << emotion;
    ASSERT_FALSE(result.skipped.has_value()) << *result.skipped;
    const DriftCm& mean = result.mean_drift;
    double worstExcessAfter = -1e9;
    double worstExcessBefore = -1e9;
    for (const ContactOutcome& contact : result.contacts) {
      if (!contact.held) {
        continue;
      }
      const DriftCm& drift = contact.held->drift;
      worstExcessAfter = std::max(worstExcessAfter, drift.after - drift.source);
      worstExcessBefore = std::max(worstExcessBefore, drift.before - drift.source);
    }
    std::printf("| %s | %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
                std::filesystem::path(relative).stem().c_str(), emotion, result.contact_count,
                mean.source, mean.before, mean.after, worstExcessBefore, worstExcessAfter);
    EXPECT_LE(mean.after, mean.source + 0.5) << relative << " " << emotion;
    EXPECT_LE(worstExcessAfter, 2.0) << relative << " " << emotion;
    // The ground covered is the source's times the stride the clip's class asks for.
    ASSERT_TRUE(result.hips_path.has_value());
    const double stride =
        segmentation.action.action == ActionClass::locomotion
            ? profileForAction(*profile, ActionClass::locomotion).acting.stride_factor
            : 1.0;
    EXPECT_NEAR(result.hips_path->output, stride * result.hips_path->source,
                0.02 * stride * result.hips_path->source + 0.01)
        << relative << " " << emotion;
  }
}

INSTANTIATE_TEST_SUITE_P(
    BandaiNamco, SharedLocomotion,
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
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-left_normal_002.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-left_normal_003.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-left_normal_004.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-right_normal_001.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-right_normal_002.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-right_normal_003.bvh",
                      "bandai-namco/neutral-batch/dataset-2_walk-turn-right_normal_004.bvh"));

// The walker rigged as RobotExpressive is: the left foot (and its toes) a root of its own, as
// an IK control, and the shin ending in a leaf "l_shin_end" where the foot is. The source pose
// is the walker's, joint for joint.
Walker withDetachedLeftFoot(const Walker& w) {
  Walker robot;
  Skeleton& s = robot.clip.skeleton;
  const int oldFoot = w.clip.skeleton.find("l_foot");
  for (int j = 0; j < w.clip.skeleton.size(); ++j) {
    s.add(w.clip.skeleton.names[j], j == oldFoot ? -1 : w.clip.skeleton.parents[j],
          w.clip.skeleton.rest[j]);
  }
  const int shin = s.find("l_shin");
  const int leaf = s.add("l_shin_end", shin, Transform{{0.0F, -kShin, 0.0F}});
  robot.clip.fps = w.clip.fps;
  robot.clip.resizeFrames(w.clip.frameCount());
  for (int k = 0; k < w.clip.frameCount(); ++k) {
    const std::vector<Transform> model = modelPose(w.clip, k);
    for (int j = 0; j < w.clip.skeleton.size(); ++j) {
      robot.clip.local(k, j) = j == oldFoot ? model[oldFoot] : w.clip.local(k, j);
    }
    robot.clip.local(k, leaf) = Transform{{0.0F, -kShin, 0.0F}};
  }
  robot.mapping = w.mapping;
  robot.segmentation = w.segmentation;
  return robot;
}

// Where the shin's leaf is from the foot it should carry, metres, at the worst frame.
float worstLeafGap(const Clip& clip) {
  float worst = 0.0F;
  for (int k = 0; k < clip.frameCount(); ++k) {
    const std::vector<Transform> model = modelPose(clip, k);
    worst = std::max(worst, glm::length(model[clip.skeleton.find("l_shin_end")].translation -
                                        model[clip.skeleton.find("l_foot")].translation));
  }
  return worst;
}

TEST(Constraints, ALegWhoseFootIsAnIkControlStaysOnItsFoot) {
  const Walker robot = withDetachedLeftFoot(makeWalker());
  ASSERT_LT(worstLeafGap(robot.clip), 1e-4F); // the source's rig keeps shin and foot together
  // Range scaling turns thigh and shin; the foot, under no leg joint, stays where it was.
  Clip output = robot.clip;
  for (int k = 0; k < output.frameCount(); ++k) {
    const float wave = std::sin(static_cast<float>(k) * 0.21F);
    for (const char* name : {"l_thigh", "l_shin"}) {
      Transform& t = output.local(k, output.skeleton.find(name));
      t.rotation = glm::normalize(t.rotation * glm::angleAxis(0.4F * wave, glm::vec3(1, 0, 0)));
    }
  }
  ASSERT_GT(worstLeafGap(output), 0.1F);
  const ConstraintResult result = applyConstraints(output, robot.clip, identityWarp(output),
                                                   robot.mapping, robot.segmentation, {});
  EXPECT_FALSE(result.skipped.has_value());
  EXPECT_LT(worstLeafGap(output), 1e-3F);
  EXPECT_FALSE(output.validate().has_value());
  // The knee bends forward as in the source, never past straight.
  const std::vector<HingeLimit> limits = measureHingeLimits(robot.clip, robot.mapping);
  const auto knee = std::find_if(limits.begin(), limits.end(),
                                 [](const HingeLimit& h) { return h.role == Role::leftLowerLeg; });
  ASSERT_NE(knee, limits.end());
  for (int k = 0; k < output.frameCount(); ++k) {
    const std::vector<Transform> model = modelPose(output, k);
    const IkChain& c = knee->chain;
    EXPECT_GE(hingeFlexion(model[c.upper].translation, model[c.lower].translation,
                           model[c.end].translation,
                           hingeAxisModel(knee->axis, model[c.lower].rotation)),
              -1e-3F)
        << "frame " << k;
  }
}

TEST(Constraints, HeelAndToeOrientationFollowTheSourceDuringContacts) {
  const Walker w = makeWalker();
  Clip output = perturb(w.clip);
  // A modifier that pitched the feet and curled the toes.
  for (int k = 0; k < output.frameCount(); ++k) {
    for (const char* name : {"l_foot", "r_foot", "l_toes", "r_toes"}) {
      Transform& t = output.local(k, output.skeleton.find(name));
      t.rotation = glm::normalize(t.rotation * glm::angleAxis(-0.2F, glm::vec3(1, 0, 0)));
    }
  }
  applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, {});
  for (const FootContact& c : w.segmentation.contacts) {
    const bool left = c.side == Side::left;
    const int foot = w.mapping.joint(left ? Role::leftFoot : Role::rightFoot);
    const int toes = w.mapping.joint(left ? Role::leftToes : Role::rightToes);
    for (int k = c.start_frame; k <= c.end_frame; ++k) {
      const std::vector<Transform> held = modelPose(output, k);
      const std::vector<Transform> source = modelPose(w.clip, k);
      EXPECT_LT(glm::degrees(angleBetween(held[foot].rotation, source[foot].rotation)), 0.1F);
      EXPECT_LT(glm::length(held[toes].translation - source[toes].translation), 1e-3F);
    }
  }
}

TEST(Constraints, OrientationOnlyTargetTurnsTheHandAlone) {
  const Walker w = makeWalker();
  Clip output = perturb(w.clip);
  const int hand = w.mapping.joint(Role::leftHand);
  const int forearm = w.mapping.joint(Role::leftLowerArm);
  for (int k = 0; k < output.frameCount(); ++k) {
    Transform& t = output.local(k, hand);
    t.rotation = glm::normalize(t.rotation * glm::angleAxis(0.6F, glm::vec3(0, 1, 0)));
  }
  const Clip before = output;
  const ConstraintResult result =
      applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation,
                       {{Role::leftHand, 0.5, false, true}});
  ASSERT_EQ(result.effector_targets.size(), 1U);
  const TargetOutcome& held = result.effector_targets[0];
  ASSERT_TRUE(held.held.has_value()) << *held.skipped;
  EXPECT_EQ(held.held->output_frame, 15);
  EXPECT_GT(held.held->errors.orientation_before_deg, 30.0);
  EXPECT_LT(held.held->errors.orientation_after_deg, 0.1);
  EXPECT_EQ(output.local(15, forearm).rotation, before.local(15, forearm).rotation);
  // Outside the hold window nothing changed.
  EXPECT_EQ(output.local(25, hand).rotation, before.local(25, hand).rotation);
}

TEST(Constraints, BadContactsAreReportedNotHeld) {
  Walker w = makeWalker();
  const Clip before = perturb(w.clip);
  Clip output = before;
  const int frames = w.clip.frameCount();
  w.segmentation.contacts = {{Side::left, 10, 5},
                             {Side::right, -3, 4},
                             {Side::left, 50, frames + 9},
                             {Side::center, 1, 9}};
  const ConstraintResult result =
      applyConstraints(output, w.clip, identityWarp(output), w.mapping, w.segmentation, {});
  EXPECT_EQ(result.contact_count, 0);
  ASSERT_EQ(result.contacts.size(), 4U);
  for (const ContactOutcome& contact : result.contacts) {
    EXPECT_TRUE(contact.not_held && !contact.held);
  }
  // No contact held: the legs only moved where the floor demanded it.
  const int thigh = w.mapping.joint(Role::rightUpperLeg);
  EXPECT_EQ(output.local(20, thigh).rotation, before.local(20, thigh).rotation);
}

TEST(FootDrift, IsTheLargestHorizontalDistanceFromTheFirstFrame) {
  const std::vector<glm::vec3> track = {
      {0, 0, 0}, {0.01F, 0.5F, 0}, {0, 0.2F, 0.03F}, {0, 0, 0.02F}};
  EXPECT_FLOAT_EQ(horizontalDrift(track, glm::vec3(0, 1, 0)), 0.03F);
}

} // namespace
} // namespace emotionize
