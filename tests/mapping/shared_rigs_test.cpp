// Every humanoid in ../shared/data maps with all required roles on the right sides; the
// non-humanoids are refused with the reason. The tables name the joint chosen for each required
// role, in this order:
//   hips, spine, head,
//   leftUpperArm, leftLowerArm, leftHand, rightUpperArm, rightLowerArm, rightHand,
//   leftUpperLeg, leftLowerLeg, leftFoot, rightUpperLeg, rightLowerLeg, rightFoot.

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/motion_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

using test::sharedData;
using RequiredJoints = std::array<std::string, 15>;

constexpr std::array<Role, 15> kRequired{Role::hips,          Role::spine,         Role::head,
                                         Role::leftUpperArm,  Role::leftLowerArm,  Role::leftHand,
                                         Role::rightUpperArm, Role::rightLowerArm, Role::rightHand,
                                         Role::leftUpperLeg,  Role::leftLowerLeg,  Role::leftFoot,
                                         Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot};

MotionFile read(const std::string& relative) {
  Result<MotionFile> file = readMotionFile(sharedData(relative), {});
  EXPECT_TRUE(file.ok()) << file.error().message();
  return file.ok() ? std::move(*file) : MotionFile{};
}

std::string jointName(const Clip& clip, const HumanoidMapping& mapping, Role role) {
  return mapping.has(role) ? clip.skeleton.names[mapping.joint(role)] : "<none>";
}

// Maps every clip of the file and checks the table, the source, warnings and a plausible frame.
void expectMapping(const std::string& relative, const RequiredJoints& expected, MatchSource source,
                   float minHeight, float maxHeight) {
  SCOPED_TRACE(relative);
  const MotionFile file = read(relative);
  ASSERT_FALSE(file.clips.empty());
  for (const Clip& clip : file.clips) {
    SCOPED_TRACE(clip.name);
    const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
    ASSERT_TRUE(mapping.ok()) << mapping.error().message();
    for (size_t i = 0; i < kRequired.size(); ++i) {
      EXPECT_EQ(jointName(clip, *mapping, kRequired[i]), expected[i]) << roleName(kRequired[i]);
      EXPECT_EQ(mapping->roles[static_cast<int>(kRequired[i])].source == MatchSource::structure,
                source == MatchSource::structure)
          << roleName(kRequired[i]);
    }
    // A side warning would mean names (or structure) put a left limb on the right.
    EXPECT_TRUE(mapping->warnings.empty()) << mapping->warnings.front();
    EXPECT_GT(mapping->frame.height_m, minHeight);
    EXPECT_LT(mapping->frame.height_m, maxHeight);
    EXPECT_NEAR(glm::dot(mapping->frame.up, mapping->frame.forward), 0.0F, 1e-4F);
    EXPECT_NEAR(glm::length(mapping->frame.right), 1.0F, 1e-4F);
  }
}

const RequiredJoints kBandai{"Hips",       "Spine",      "Head",       "UpperArm_L", "LowerArm_L",
                             "Hand_L",     "UpperArm_R", "LowerArm_R", "Hand_R",     "UpperLeg_L",
                             "LowerLeg_L", "Foot_L",     "UpperLeg_R", "LowerLeg_R", "Foot_R"};

std::vector<std::string> bvhFilesIn(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(sharedData(folder))) {
    if (entry.path().extension() == ".bvh") {
      files.push_back(folder + "/" + entry.path().filename().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SharedRigs, BandaiNamcoCalibrationClips) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration");
  const std::vector<std::string> files = bvhFilesIn("bandai-namco/calibration");
  EXPECT_EQ(files.size(), 20U);
  for (const std::string& file : files) {
    expectMapping(file, kBandai, MatchSource::name, 1.1F, 2.0F);
  }
}

TEST(SharedRigs, BandaiNamcoNeutralBatchClips) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/neutral-batch");
  const std::vector<std::string> files = bvhFilesIn("bandai-namco/neutral-batch");
  EXPECT_EQ(files.size(), 40U);
  for (const std::string& file : files) {
    expectMapping(file, kBandai, MatchSource::name, 1.1F, 2.0F);
  }
}

TEST(SharedRigs, BandaiNamcoOptionalRoles) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  const MotionFile file = read("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips.front();
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  EXPECT_EQ(jointName(clip, *mapping, Role::chest), "Chest");
  EXPECT_EQ(jointName(clip, *mapping, Role::upperChest), "<none>");
  EXPECT_EQ(jointName(clip, *mapping, Role::neck), "Neck");
  EXPECT_EQ(jointName(clip, *mapping, Role::leftShoulder), "Shoulder_L");
  EXPECT_EQ(jointName(clip, *mapping, Role::rightToes), "Toes_R");
  // The zero-rotation pose lies along +X: the frame comes from the standing first frame.
  EXPECT_GT(mapping->frame.up.y, 0.95F);
}

TEST(SharedRigs, CmuDerivedJointLocationNames) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/cmu1_jumping_jacks.bvh");
  expectMapping("bvh/animated-drawings/cmu1_jumping_jacks.bvh",
                {"Hips", "lowerback", "Head", "LeftShoulder", "LeftElbow", "LeftWrist",
                 "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee", "LeftAnkle",
                 "RightHip", "RightKnee", "RightAnkle"},
                MatchSource::name, 1.5F, 1.9F);
  const MotionFile file = read("bvh/animated-drawings/cmu1_jumping_jacks.bvh");
  const Clip& clip = file.clips.front();
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok());
  EXPECT_EQ(jointName(clip, *mapping, Role::leftShoulder), "LeftCollar");
  EXPECT_EQ(jointName(clip, *mapping, Role::upperChest), "Chest2");
  EXPECT_EQ(jointName(clip, *mapping, Role::neck), "lowerneck");
  EXPECT_EQ(jointName(clip, *mapping, Role::leftToes), "LeftToe");
}

const RequiredJoints kMixamoStyle{"Hips",        "Spine",     "Head",     "LeftArm",
                                  "LeftForeArm", "LeftHand",  "RightArm", "RightForeArm",
                                  "RightHand",   "LeftUpLeg", "LeftLeg",  "LeftFoot",
                                  "RightUpLeg",  "RightLeg",  "RightFoot"};

TEST(SharedRigs, FairCapturesStandingAlongZ) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/fair1_wave_hello.bvh");
  for (const std::string file :
       {"bvh/animated-drawings/fair1_wave_hello.bvh", "bvh/animated-drawings/fair1_zombie.bvh"}) {
    expectMapping(file, kMixamoStyle, MatchSource::name, 1.4F, 1.9F);
    const MotionFile motion = read(file);
    const Result<HumanoidMapping> mapping = mapHumanoid(motion.clips.front(), {});
    ASSERT_TRUE(mapping.ok());
    EXPECT_GT(mapping->frame.up.z, 0.95F) << file;
  }
}

TEST(SharedRigs, RokokoMixamoPreset) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/rokoko_jesse_dance.bvh");
  expectMapping("bvh/animated-drawings/rokoko_jesse_dance.bvh", kMixamoStyle, MatchSource::name,
                1.4F, 1.9F);
}

TEST(SharedRigs, PirouettePoserNames) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/three-js/pirouette.bvh");
  expectMapping("bvh/three-js/pirouette.bvh",
                {"hip", "abdomen", "head", "lShldr", "lForeArm", "lHand", "rShldr", "rForeArm",
                 "rHand", "lThigh", "lShin", "lFoot", "rThigh", "rShin", "rFoot"},
                MatchSource::name, 1.3F, 1.9F);
}

TEST(SharedRigs, CesiumManUnnamedJointsMapByStructure) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  // The same skeleton as RiggedFigure, whose names say node16 is the left arm.
  expectMapping("gltf/CesiumMan/CesiumMan.gltf",
                {"node2", "node11", "node20", "node16", "node17", "node18", "node13", "node14",
                 "node15", "node7", "node8", "node9", "node3", "node4", "node5"},
                MatchSource::structure, 1.0F, 1.4F);
}

TEST(SharedRigs, RiggedFigureMapsByStructureOnItsNamedSides) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RiggedFigure/RiggedFigure.gltf");
  expectMapping("gltf/RiggedFigure/RiggedFigure.gltf",
                {"torso_joint_1", "torso_joint_2", "neck_joint_2", "arm_joint_L_1", "arm_joint_L_2",
                 "arm_joint_L_3", "arm_joint_R_1", "arm_joint_R_2", "arm_joint_R_3",
                 "leg_joint_L_1", "leg_joint_L_2", "leg_joint_L_3", "leg_joint_R_1",
                 "leg_joint_R_2", "leg_joint_R_3"},
                MatchSource::structure, 1.0F, 1.4F);
}

TEST(SharedRigs, RobotExpressiveEveryAnimation) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  // No hand joints: the palm of the middle finger stands in; the IK feet hang off the root.
  expectMapping("gltf/RobotExpressive/RobotExpressive.glb",
                {"Hips", "Abdomen", "Head", "UpperArm.L", "LowerArm.L", "Palm2.L", "UpperArm.R",
                 "LowerArm.R", "Palm2.R", "UpperLeg.L", "LowerLeg.L", "Foot.L", "UpperLeg.R",
                 "LowerLeg.R", "Foot.R"},
                MatchSource::name, 3.0F, 5.0F);
}

void expectRefused(const std::string& relative, const std::vector<std::string>& parts) {
  SCOPED_TRACE(relative);
  const MotionFile file = read(relative);
  ASSERT_FALSE(file.clips.empty());
  for (const Clip& clip : file.clips) {
    const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
    ASSERT_FALSE(mapping.ok()) << clip.name;
    for (const std::string& part : parts) {
      EXPECT_NE(mapping.error().message().find(part), std::string::npos)
          << mapping.error().message();
    }
  }
}

TEST(SharedRigs, RiggedSimpleAndSimpleSkinAreRefused) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RiggedSimple/RiggedSimple.gltf");
  EMOTIONIZE_REQUIRE_SHARED("gltf/SimpleSkin/SimpleSkin.gltf");
  const std::vector<std::string> parts{
      "not a humanoid rig: roles not found: hips, spine, head, leftUpperArm, leftLowerArm, "
      "leftHand, rightUpperArm, rightLowerArm, rightHand, leftUpperLeg, leftLowerLeg, leftFoot, "
      "rightUpperLeg, rightLowerLeg, rightFoot; no joint branches into two legs and a spine that "
      "carries two arms and a head",
      "supply a mapping with --map FILE.json or a character file"};
  expectRefused("gltf/RiggedSimple/RiggedSimple.gltf", parts);
  expectRefused("gltf/SimpleSkin/SimpleSkin.gltf", parts);
}

TEST(SharedRigs, FoxIsRefusedAsNotStanding) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/Fox/Fox.glb");
  expectRefused("gltf/Fox/Fox.glb",
                {"not a humanoid rig: the spine ('b_Hip_01' to 'b_Head_05') is ",
                 " degrees from the legs' direction, a standing humanoid's is under 60",
                 "if it is one, supply a mapping with --map FILE.json"});
}

} // namespace
} // namespace emotionize
