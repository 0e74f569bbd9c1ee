// Hand-written rigs, one per naming convention, plus rigs mapped by structure, a mirrored rig
// and non-humanoids. The template's keys for roles are the role names, so each test's expected
// mapping is "every role key it names maps to that joint".

#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "mapping/humanoid_rigs.hpp"
#include "mapping/joint_mapper.hpp"

namespace emotionize {
namespace {

using test::humanoidClip;
using test::SidedNames;
using test::sidedNames;
using Names = std::map<std::string, std::string>;

std::string jointName(const Clip& clip, const HumanoidMapping& mapping, Role role) {
  return mapping.has(role) ? clip.skeleton.names[mapping.joint(role)] : "<none>";
}

// Every role the rig names maps to that joint, found the expected way, with no warning.
void expectTemplateRoles(const Names& names, MatchSource source = MatchSource::name) {
  const Clip clip = humanoidClip(names);
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  for (const RoleInfo& info : roleTable()) {
    const auto named = names.find(std::string(info.name));
    const std::string expected = named == names.end() ? "<none>" : named->second;
    EXPECT_EQ(jointName(clip, *mapping, info.role), expected) << info.name;
    if (mapping->has(info.role) &&
        (info.role == Role::hips || info.role == Role::head || info.side != Side::center)) {
      EXPECT_EQ(mapping->roles[static_cast<int>(info.role)].source, source) << info.name;
    }
  }
  for (const std::string& warning : mapping->warnings) {
    ADD_FAILURE() << "unexpected warning: " << warning;
  }
}

TEST(JointMapper, Mixamo) {
  Names names = sidedNames({{"hips", "mixamorig:Hips"},
                            {"spine", "mixamorig:Spine"},
                            {"chest", "mixamorig:Spine1"},
                            {"upperChest", "mixamorig:Spine2"},
                            {"neck", "mixamorig:Neck"},
                            {"head", "mixamorig:Head"},
                            {"headEnd", "mixamorig:HeadTop_End"}},
                           {{"Shoulder", "Shoulder"},
                            {"UpperArm", "Arm"},
                            {"LowerArm", "ForeArm"},
                            {"Hand", "Hand"},
                            {"Index1", "HandIndex1"},
                            {"UpperLeg", "UpLeg"},
                            {"LowerLeg", "Leg"},
                            {"Foot", "Foot"},
                            {"Toes", "ToeBase"},
                            {"ToesEnd", "Toe_End"}},
                           {"mixamorig:Left", "", "mixamorig:Right", ""});
  expectTemplateRoles(names);
}

TEST(JointMapper, MixedMixamoPrefixesAndNone) {
  Names names = sidedNames({{"hips", "mixamorig1:Hips"},
                            {"spine", "Spine"},
                            {"chest", "mixamorig:Spine1"},
                            {"neck", "mixamorig1:Neck"},
                            {"head", "Head"}},
                           {{"UpperArm", "Arm"},
                            {"LowerArm", "ForeArm"},
                            {"Hand", "Hand"},
                            {"UpperLeg", "UpLeg"},
                            {"LowerLeg", "Leg"},
                            {"Foot", "Foot"}},
                           {"mixamorig1:Left", "", "Right", ""});
  names["leftShoulder"] = "mixamorig:LeftShoulder";
  names["rightShoulder"] = "mixamorig1_RightShoulder";
  expectTemplateRoles(names);
}

TEST(JointMapper, TwistBonesAndFingersAreNotMainJoints) {
  Names names =
      sidedNames({{"hips", "Hips"}, {"spine", "Spine"}, {"neck", "Neck"}, {"head", "Head"}},
                 {{"Shoulder", "Shoulder"},
                  {"UpperArm", "Arm"},
                  {"ArmTwist", "ArmTwist"},
                  {"LowerArm", "ForeArm"},
                  {"ForeArmTwist", "ForeArmTwist"},
                  {"Hand", "Hand"},
                  {"Index1", "HandIndex1"},
                  {"Index2", "HandIndex2"},
                  {"Index3", "HandIndex3"},
                  {"UpperLeg", "UpLeg"},
                  {"LowerLeg", "Leg"},
                  {"Foot", "Foot"}},
                 {"Left", "", "Right", ""});
  expectTemplateRoles(names);
}

TEST(JointMapper, UnrealMannequinWithTwistBones) {
  Names names = sidedNames({{"root", "root"},
                            {"hips", "pelvis"},
                            {"spine", "spine_01"},
                            {"chest", "spine_02"},
                            {"upperChest", "spine_03"},
                            {"neck", "neck_01"},
                            {"head", "head"}},
                           {{"Shoulder", "clavicle"},
                            {"UpperArm", "upperarm"},
                            {"ArmTwist", "upperarm_twist_01"},
                            {"LowerArm", "lowerarm"},
                            {"ForeArmTwist", "lowerarm_twist_01"},
                            {"Hand", "hand"},
                            {"Index1", "index_01"},
                            {"UpperLeg", "thigh"},
                            {"LowerLeg", "calf"},
                            {"Foot", "foot"},
                            {"Toes", "ball"}},
                           {"", "_l", "", "_r"});
  expectTemplateRoles(names);
}

TEST(JointMapper, Biped) {
  for (const std::string sep : {" ", "_"}) {
    const std::string bip = sep == " " ? "Bip01" : "Bip001";
    Names names = sidedNames({{"root", bip},
                              {"hips", bip + sep + "Pelvis"},
                              {"spine", bip + sep + "Spine"},
                              {"chest", bip + sep + "Spine1"},
                              {"neck", bip + sep + "Neck"},
                              {"head", bip + sep + "Head"}},
                             {{"Shoulder", "Clavicle"},
                              {"UpperArm", "UpperArm"},
                              {"LowerArm", "Forearm"},
                              {"Hand", "Hand"},
                              {"Index1", "Finger1"},
                              {"UpperLeg", "Thigh"},
                              {"LowerLeg", "Calf"},
                              {"Foot", "Foot"},
                              {"Toes", "Toe0"}},
                             {bip + sep + "L" + sep, "", bip + sep + "R" + sep, ""});
    SCOPED_TRACE(bip);
    expectTemplateRoles(names);
  }
}

TEST(JointMapper, CmuStyleWithHipJointsAndTwoNecks) {
  Names names = sidedNames({{"hips", "Hips"},
                            {"spine", "LowerBack"},
                            {"chest", "Spine"},
                            {"upperChest", "Spine1"},
                            {"neck", "Neck"},
                            {"head", "Head"}},
                           {{"HipJoint", "HipJoint"},
                            {"Shoulder", "Shoulder"},
                            {"UpperArm", "Arm"},
                            {"LowerArm", "ForeArm"},
                            {"Hand", "Hand"},
                            {"UpperLeg", "UpLeg"},
                            {"LowerLeg", "Leg"},
                            {"Foot", "Foot"},
                            {"Toes", "ToeBase"}},
                           {"Left", "", "Right", ""});
  // CMU spells the pelvis side bones LHipJoint/RHipJoint.
  names["leftHipJoint"] = "LHipJoint";
  names["rightHipJoint"] = "RHipJoint";
  expectTemplateRoles(names);
}

TEST(JointMapper, JointLocationNamesCollarShoulderElbowWrist) {
  // The CMU-derived AnimatedDrawings naming: "Shoulder" is the upper arm here.
  Names names = sidedNames({{"hips", "Hips"},
                            {"spine", "lowerback"},
                            {"chest", "Chest"},
                            {"upperChest", "Chest2"},
                            {"neck", "lowerneck"},
                            {"head", "Head"}},
                           {{"Shoulder", "Collar"},
                            {"UpperArm", "Shoulder"},
                            {"LowerArm", "Elbow"},
                            {"Hand", "Wrist"},
                            {"UpperLeg", "Hip"},
                            {"LowerLeg", "Knee"},
                            {"Foot", "Ankle"},
                            {"Toes", "Toe"}},
                           {"Left", "", "Right", ""});
  expectTemplateRoles(names);
}

TEST(JointMapper, BandaiNamco) {
  Names names = sidedNames({{"root", "joint_Root"},
                            {"hips", "Hips"},
                            {"spine", "Spine"},
                            {"chest", "Chest"},
                            {"neck", "Neck"},
                            {"head", "Head"},
                            {"headEnd", "Head_end"}},
                           {{"Shoulder", "Shoulder"},
                            {"UpperArm", "UpperArm"},
                            {"LowerArm", "LowerArm"},
                            {"Hand", "Hand"},
                            {"HandEnd", "Hand"},
                            {"UpperLeg", "UpperLeg"},
                            {"LowerLeg", "LowerLeg"},
                            {"Foot", "Foot"},
                            {"Toes", "Toes"}},
                           {"", "_L", "", "_R"});
  names["leftHandEnd"] = "Hand_L_end";
  names["rightHandEnd"] = "Hand_R_end";
  expectTemplateRoles(names);
}

TEST(JointMapper, PoserDaz) {
  Names names = sidedNames({{"hips", "hip"},
                            {"spine", "abdomen"},
                            {"chest", "chest"},
                            {"neck", "neck"},
                            {"head", "head"}},
                           {{"HipJoint", "Buttock"},
                            {"Shoulder", "Collar"},
                            {"UpperArm", "Shldr"},
                            {"LowerArm", "ForeArm"},
                            {"Hand", "Hand"},
                            {"Index1", "Index1"},
                            {"UpperLeg", "Thigh"},
                            {"LowerLeg", "Shin"},
                            {"Foot", "Foot"}},
                           {"l", "", "r", ""});
  expectTemplateRoles(names);
}

TEST(JointMapper, BlenderDotAndUnderscoreSides) {
  const std::map<std::string, std::string> parts{
      {"Shoulder", "shoulder"}, {"UpperArm", "upper_arm"},
      {"LowerArm", "forearm"},  {"Hand", "hand"},
      {"UpperLeg", "thigh"},    {"LowerLeg", "shin"},
      {"Foot", "foot"},         {"Toes", "toe"}};
  const Names center{
      {"hips", "hips"}, {"spine", "spine"}, {"chest", "chest"}, {"neck", "neck"}, {"head", "head"}};
  expectTemplateRoles(sidedNames(center, parts, {"", ".L", "", ".R"}));
  expectTemplateRoles(sidedNames(center, parts, {"DEF-", "_l", "DEF-", "_r"}));
}

TEST(JointMapper, VrmUnityAndVroidNames) {
  const std::map<std::string, std::string> parts{{"Shoulder", "Shoulder"}, {"UpperArm", "UpperArm"},
                                                 {"LowerArm", "LowerArm"}, {"Hand", "Hand"},
                                                 {"UpperLeg", "UpperLeg"}, {"LowerLeg", "LowerLeg"},
                                                 {"Foot", "Foot"},         {"Toes", "Toes"}};
  expectTemplateRoles(sidedNames({{"hips", "hips"},
                                  {"spine", "spine"},
                                  {"chest", "chest"},
                                  {"upperChest", "upperChest"},
                                  {"neck", "neck"},
                                  {"head", "head"}},
                                 parts, {"left", "", "right", ""}));
  expectTemplateRoles(sidedNames({{"hips", "Hips"},
                                  {"spine", "Spine"},
                                  {"chest", "Chest"},
                                  {"upperChest", "UpperChest"},
                                  {"neck", "Neck"},
                                  {"head", "Head"}},
                                 parts, {"Left", "", "Right", ""}));
  expectTemplateRoles(sidedNames({{"hips", "J_Bip_C_Hips"},
                                  {"spine", "J_Bip_C_Spine"},
                                  {"chest", "J_Bip_C_Chest"},
                                  {"upperChest", "J_Bip_C_UpperChest"},
                                  {"neck", "J_Bip_C_Neck"},
                                  {"head", "J_Bip_C_Head"}},
                                 parts, {"J_Bip_L_", "", "J_Bip_R_", ""}));
}

// Every template joint, named "joint_<n>" in template order.
Names numberedNames(bool withExtras) {
  Names names;
  int n = 0;
  for (const test::TemplateJoint& joint : test::humanoidTemplate()) {
    const bool extra = joint.key.find("Twist") != std::string::npos ||
                       joint.key.find("Index") != std::string::npos ||
                       joint.key.find("HipJoint") != std::string::npos ||
                       joint.key.find("End") != std::string::npos;
    // End sites carry the BVH reader's "_end" suffix.
    const bool end = joint.key.find("End") != std::string::npos;
    if (!extra || withExtras) {
      names[joint.key] = "joint_" + std::to_string(n) + (end ? "_end" : "");
    }
    ++n;
  }
  return names;
}

TEST(JointMapper, UnnamedRigMapsByStructure) {
  Names names = numberedNames(false);
  names.erase("root");
  expectTemplateRoles(names, MatchSource::structure);
}

TEST(JointMapper, StructureSkipsPelvisBonesAndFollowsTheLongestFinger) {
  Names names = numberedNames(true);
  // Twist bones hang off the upper arm and forearm as second children, fingers off the hand,
  // pelvis side bones sit on the hips: none of them may become a main joint.
  expectTemplateRoles(names, MatchSource::structure);
}

Names mixamoNames() {
  return sidedNames({{"hips", "Hips"}, {"spine", "Spine"}, {"neck", "Neck"}, {"head", "Head"}},
                    {{"Shoulder", "Shoulder"},
                     {"UpperArm", "Arm"},
                     {"LowerArm", "ForeArm"},
                     {"Hand", "Hand"},
                     {"UpperLeg", "UpLeg"},
                     {"LowerLeg", "Leg"},
                     {"Foot", "Foot"},
                     {"Toes", "ToeBase"}},
                    {"Left", "", "Right", ""});
}

TEST(JointMapper, APoseByNameAndByStructure) {
  for (const Names& names : {mixamoNames(), numberedNames(true)}) {
    const Clip clip = humanoidClip(names, {.arm_drop_deg = 45.0F});
    const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
    ASSERT_TRUE(mapping.ok()) << mapping.error().message();
    for (const Role role : {Role::leftUpperArm, Role::leftHand, Role::rightLowerArm,
                            Role::rightHand, Role::leftFoot, Role::head}) {
      EXPECT_EQ(jointName(clip, *mapping, role), names.at(std::string(roleName(role))))
          << roleName(role);
    }
    EXPECT_TRUE(mapping->warnings.empty());
  }
}

TEST(JointMapper, RestPoseLyingAlongXUsesTheStandingFirstFrame) {
  Clip clip = humanoidClip(mixamoNames());
  // Zero rotation lies along +X (as Bandai Namco's rigs do); the animation stands it up.
  clip.skeleton.rest[0].rotation =
      glm::angleAxis(glm::radians(-90.0F), glm::vec3{0.0F, 0.0F, 1.0F});
  clip.resizeFrames(2);
  clip.local(0, 0).rotation = glm::quat{1.0F, 0.0F, 0.0F, 0.0F};
  clip.local(1, 0).rotation = glm::quat{1.0F, 0.0F, 0.0F, 0.0F};
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  EXPECT_EQ(jointName(clip, *mapping, Role::leftUpperArm), "LeftArm");
  EXPECT_NEAR(mapping->frame.up.y, 1.0F, 1e-2F);
  EXPECT_NEAR(mapping->frame.forward.z, 1.0F, 1e-2F);
  EXPECT_TRUE(mapping->warnings.empty());
}

TEST(JointMapper, CharacterFrameOfATPoseFacingPlusZ) {
  const Clip clip = humanoidClip(numberedNames(true));
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  const CharacterFrame& frame = mapping->frame;
  EXPECT_NEAR(frame.up.y, 1.0F, 1e-3F);
  EXPECT_NEAR(frame.forward.z, 1.0F, 1e-3F);
  EXPECT_NEAR(frame.right.x, -1.0F, 1e-3F);
  // Head end site at 1.8 m, toes at 0.02 m.
  EXPECT_NEAR(frame.height_m, 1.78F, 5e-3F);
}

TEST(JointMapper, HeightWithoutACrownJointIsEstimatedFromTheHeadJoint) {
  Names names = numberedNames(false);
  ASSERT_EQ(names.count("headEnd"), 0U);
  const Result<HumanoidMapping> mapping = mapHumanoid(humanoidClip(names), {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  // Head joint 1.6 m, toes 0.02 m: (1.6 - 0.02) / 0.9.
  EXPECT_NEAR(mapping->frame.height_m, 1.7556F, 5e-3F);
}

TEST(JointMapper, MirroredRigWarnsThatLeftLiesOnTheRight) {
  const Clip clip =
      humanoidClip(sidedNames({{"hips", "Hips"}, {"spine", "Spine"}, {"head", "Head"}},
                              {{"UpperArm", "Arm"},
                               {"LowerArm", "ForeArm"},
                               {"Hand", "Hand"},
                               {"UpperLeg", "UpLeg"},
                               {"LowerLeg", "Leg"},
                               {"Foot", "Foot"},
                               {"Toes", "ToeBase"}},
                              {"Left", "", "Right", ""}),
                   {.mirror = true});
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  EXPECT_EQ(jointName(clip, *mapping, Role::leftUpperArm), "LeftArm");
  ASSERT_FALSE(mapping->warnings.empty());
  EXPECT_EQ(mapping->warnings.front(),
            "leftUpperArm 'LeftArm' lies to the character's right of rightUpperArm 'RightArm' "
            "(the rig may be mirrored; check it or supply --map FILE.json)");
}

TEST(JointMapper, NamesThatDisagreeWithTheStructureWarn) {
  Names names = mixamoNames();
  // Names shifted one joint towards the body: the clavicle is called the upper arm.
  names["leftShoulder"] = "LeftArm";
  names["leftUpperArm"] = "LeftForeArm";
  names["leftLowerArm"] = "LeftHand";
  names["leftHand"] = "LeftWrist";
  const Clip clip = humanoidClip(names);
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  EXPECT_EQ(jointName(clip, *mapping, Role::leftUpperArm), "LeftArm");
  ASSERT_FALSE(mapping->warnings.empty());
  EXPECT_EQ(mapping->warnings.front(),
            "leftUpperArm: the name says 'LeftArm', the structure suggests 'LeftForeArm'");
}

TEST(JointMapper, OverridesWinAndAreMarkedUser) {
  const Names names = numberedNames(true);
  const Clip clip = humanoidClip(names);
  MappingOverrides overrides;
  // The index finger as the hand, on purpose: the user knows best.
  overrides.joints[Role::leftHand] = names.at("leftIndex1");
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, overrides);
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  EXPECT_EQ(mapping->roles[static_cast<int>(Role::leftHand)].source, MatchSource::user);
  EXPECT_EQ(jointName(clip, *mapping, Role::leftHand), names.at("leftIndex1"));
  EXPECT_EQ(jointName(clip, *mapping, Role::rightHand), names.at("rightHand"));
}

TEST(JointMapper, OverrideWithUnknownJointNamesTheKey) {
  const Clip clip = humanoidClip(numberedNames(false));
  MappingOverrides overrides;
  overrides.origin = "rig.map.json";
  overrides.joints[Role::leftHand] = "NoSuchJoint";
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, overrides);
  ASSERT_FALSE(mapping.ok());
  EXPECT_EQ(mapping.error().message(),
            "rig.map.json: /leftHand: no joint named 'NoSuchJoint' in clip 'rig'");
}

TEST(JointMapper, OverrideMappingOneJointTwiceIsAnError) {
  const Clip clip = humanoidClip(numberedNames(false));
  MappingOverrides overrides;
  overrides.joints[Role::leftHand] = "joint_1";
  overrides.joints[Role::rightHand] = "joint_1";
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, overrides);
  ASSERT_FALSE(mapping.ok());
  EXPECT_EQ(mapping.error().message(), "/rightHand: joint 'joint_1' is already mapped to leftHand");
}

TEST(JointMapper, ChainIsRefusedListingMissingRolesAndHowToMap) {
  Clip clip;
  clip.name = "chain";
  clip.skeleton.add("Bone", -1, Transform{});
  clip.skeleton.add("Bone.001", 0, Transform{{0.0F, 1.0F, 0.0F}});
  clip.resizeFrames(1);
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_FALSE(mapping.ok());
  const std::string message = mapping.error().message();
  EXPECT_NE(message.find("chain: not a humanoid rig: roles not found: hips, spine, head, "
                         "leftUpperArm"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("no joint branches into two legs"), std::string::npos) << message;
  EXPECT_NE(message.find("--map FILE.json"), std::string::npos) << message;
}

TEST(JointMapper, VeryDeepChainIsRefusedNotOverflowed) {
  Clip clip;
  clip.name = "rope";
  for (int i = 0; i < 200000; ++i) {
    clip.skeleton.add("link" + std::to_string(i), i - 1, Transform{{0.0F, 0.01F, 0.0F}});
  }
  clip.resizeFrames(1);
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_FALSE(mapping.ok());
  EXPECT_NE(mapping.error().message().find("(the skeleton has 200000 joints)"), std::string::npos)
      << mapping.error().message();
}

// A four-legged animal with humanoid names: horizontal spine, "arms" standing on the ground.
Clip quadruped() {
  Clip clip;
  clip.name = "dog";
  Skeleton& s = clip.skeleton;
  const auto at = [](float x, float y, float z) { return Transform{{x, y, z}}; };
  const int hips = s.add("Hips", -1, at(0.0F, 0.6F, -0.4F));
  const int spine = s.add("Spine", hips, at(0.0F, 0.0F, 0.3F));
  const int chest = s.add("Chest", spine, at(0.0F, 0.0F, 0.4F));
  const int neck = s.add("Neck", chest, at(0.0F, 0.1F, 0.1F));
  s.add("Head", neck, at(0.0F, 0.1F, 0.15F));
  for (const float side : {1.0F, -1.0F}) {
    const std::string p = side > 0.0F ? "Left" : "Right";
    const int arm = s.add(p + "Arm", chest, at(side * 0.12F, -0.05F, 0.0F));
    const int fore = s.add(p + "ForeArm", arm, at(0.0F, -0.25F, 0.0F));
    s.add(p + "Hand", fore, at(0.0F, -0.28F, 0.02F));
    const int up = s.add(p + "UpLeg", hips, at(side * 0.12F, -0.05F, 0.0F));
    const int leg = s.add(p + "Leg", up, at(0.0F, -0.25F, 0.0F));
    const int foot = s.add(p + "Foot", leg, at(0.0F, -0.28F, 0.0F));
    s.add(p + "ToeBase", foot, at(0.0F, -0.02F, 0.06F));
  }
  clip.resizeFrames(1);
  return clip;
}

TEST(JointMapper, QuadrupedWithHumanoidNamesIsRefused) {
  const Result<HumanoidMapping> mapping = mapHumanoid(quadruped(), {});
  ASSERT_FALSE(mapping.ok());
  EXPECT_EQ(mapping.error().message(),
            "dog: not a humanoid rig: the spine ('Hips' to 'Head') is 84 degrees from the "
            "legs' direction, a standing humanoid's is under 60, and both 'hands' ('LeftHand', "
            "'RightHand') are down at the feet like the paws of a four-legged animal; if it is "
            "one, supply a mapping with --map FILE.json or a character file (role -> joint "
            "name, e.g. {\"hips\": \"pelvis\", \"leftUpperArm\": \"arm_L\"}; `emotionize map "
            "INPUT --write-json FILE.json` writes what was found as a starting point)");
}

} // namespace
} // namespace emotionize
