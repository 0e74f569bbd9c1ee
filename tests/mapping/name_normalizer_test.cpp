#include <gtest/gtest.h>

#include "mapping/name_normalizer.hpp"
#include "mapping/naming_presets.hpp"

namespace emotionize {
namespace {

struct Case {
  const char* name;
  Side side;
  const char* core;
};

TEST(NameNormalizer, StripsPrefixesSidesAndNumbers) {
  const Case cases[] = {
      {"mixamorig:LeftForeArm", Side::left, "forearm"},
      {"mixamorig1:RightUpLeg", Side::right, "upleg"},
      {"Bip01 L UpperArm", Side::left, "upperarm"},
      {"Bip001_R_Toe0", Side::right, "toe"},
      {"Bip01 Spine1", Side::center, "spine"},
      {"LHipJoint", Side::left, "hipjoint"},
      {"lShldr", Side::left, "shldr"},
      {"UpperArm_L", Side::left, "upperarm"},
      {"clavicle_r", Side::right, "clavicle"},
      {"upper_arm.L", Side::left, "upperarm"},
      {"J_Bip_C_UpperChest", Side::center, "upperchest"},
      {"J_Bip_R_LowerLeg", Side::right, "lowerleg"},
      {"upperarm_twist_01_l", Side::left, "upperarmtwist"},
      {"b_LeftLeg01_015", Side::left, "leg"},
      {"leftarm", Side::left, "arm"},
      {"LowerLeg.L#58", Side::left, "lowerleg"},
      {"lowerback", Side::center, "lowerback"},
      {"joint_12", Side::center, "joint"},
  };
  for (const Case& c : cases) {
    const NormalizedName n = normalizeJointName(c.name);
    EXPECT_EQ(n.side, c.side) << c.name;
    EXPECT_EQ(n.core, c.core) << c.name;
    EXPECT_FALSE(n.end_marker) << c.name;
  }
}

TEST(NameNormalizer, EndMarkers) {
  for (const char* name :
       {"Hand_L_end", "mixamorig:HeadTop_End", "LeftHandEnd", "Bip01 L Toe0Nub"}) {
    EXPECT_TRUE(normalizeJointName(name).end_marker) << name;
    EXPECT_FALSE(partFromName(name).has_value()) << name;
  }
}

TEST(NamingPresets, PartsAndWhatIsNoPart) {
  EXPECT_EQ(partFromName("hip")->part, BodyPart::hips);
  EXPECT_EQ(partFromName("LeftHip")->part, BodyPart::upperLeg);
  EXPECT_EQ(partFromName("Shoulder_L")->part, BodyPart::shoulderOrUpperArm);
  EXPECT_EQ(partFromName("ball_r")->part, BodyPart::toes);
  EXPECT_EQ(partFromName("Bip01 Pelvis")->part, BodyPart::hips);
  EXPECT_EQ(partFromName("spine_05")->part, BodyPart::spine);
  // Twist bones, fingers, eyes, props and sideless limbs name no part.
  for (const char* name : {"LeftArmTwist", "upperarm_twist_01_l", "LeftHandIndex1", "leftEye",
                           "weapon_r", "Hand", "LeftHead", "Left Right Arm", "joint_Root"}) {
    EXPECT_FALSE(partFromName(name).has_value()) << name;
  }
}

} // namespace
} // namespace emotionize
