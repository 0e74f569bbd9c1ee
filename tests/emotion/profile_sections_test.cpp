// Action-aware profiles (emotion/profile.hpp): a shared base with /locomotion and /gesture
// sections over it, the acting keys, strict errors inside sections, and --intensity on both.

#include <cmath>

#include <gtest/gtest.h>

#include "emotion/profile_parser.hpp"
#include "emotion/profile_schema.hpp"

namespace emotionize {
namespace {

std::string errorOf(const std::string& json) {
  const Result<EmotionProfile> result = parseEmotionProfile(json, "angry.json");
  return result.ok() ? "(parsed)" : result.error().message();
}

const char* kSectioned = R"({
  "name": "angry",
  "range": {"scale_A": 0.9, "scale_B": 1.5},
  "trunk": {"flexion_deg": 4},
  "locomotion": {
    "range": {"scale_A": 2.1},
    "posture": {"head": {"pitch_deg": 16, "compensate_children": true}},
    "trunk": {"flexion_deg": 13},
    "stride": {"factor": 1.28}
  },
  "gesture": {"range": {"scale_A": 0.3}}
})";

TEST(ProfileSections, EachClassGetsTheBaseWithItsSectionOverIt) {
  const Result<EmotionProfile> p = parseEmotionProfile(kSectioned, "angry.json");
  ASSERT_TRUE(p.ok()) << p.error().message();
  // The base is what the profile's own fields hold.
  EXPECT_DOUBLE_EQ(p->range.scale_A, 0.9);
  EXPECT_DOUBLE_EQ(p->acting.trunk_flexion_deg, 4.0);
  EXPECT_TRUE(p->section(ActionClass::locomotion).present);

  const EmotionProfile walk = profileForAction(*p, ActionClass::locomotion);
  EXPECT_DOUBLE_EQ(walk.range.scale_A, 2.1);
  EXPECT_DOUBLE_EQ(walk.range.scale_B, 1.5); // not in the section: the base's
  EXPECT_DOUBLE_EQ(walk.posture[PostureGroup::head].pitch_deg, 16.0);
  EXPECT_TRUE(walk.posture[PostureGroup::head].compensate_children);
  EXPECT_DOUBLE_EQ(walk.acting.trunk_flexion_deg, 13.0);
  EXPECT_DOUBLE_EQ(walk.acting.stride_factor, 1.28);
  EXPECT_FALSE(walk.section(ActionClass::locomotion).present); // resolved: no sections left

  const EmotionProfile bow = profileForAction(*p, ActionClass::gesture);
  EXPECT_DOUBLE_EQ(bow.range.scale_A, 0.3);
  EXPECT_DOUBLE_EQ(bow.range.scale_B, 1.5);
  EXPECT_DOUBLE_EQ(bow.acting.trunk_flexion_deg, 4.0);
  EXPECT_DOUBLE_EQ(bow.acting.stride_factor, 1.0);
  EXPECT_FALSE(bow.posture[PostureGroup::head].compensate_children);
}

TEST(ProfileSections, AProfileWithoutSectionsIsTheSameForBothClasses) {
  const Result<EmotionProfile> p =
      parseEmotionProfile(R"({"name": "sad", "range": {"scale_A": 0.5}})", "sad.json");
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(p->section(ActionClass::gesture).present);
  EXPECT_DOUBLE_EQ(profileForAction(*p, ActionClass::locomotion).range.scale_A, 0.5);
  EXPECT_DOUBLE_EQ(profileForAction(*p, ActionClass::gesture).range.scale_A, 0.5);
}

TEST(ProfileSections, ErrorsInsideASectionNameTheirWholePath) {
  EXPECT_EQ(errorOf(R"({"name": "a", "locomotion": {"range": {"scale_a": 1}}})"),
            "angry.json: /locomotion/range/scale_a: unknown key; did you mean 'scale_A'?");
  EXPECT_EQ(errorOf(R"({"name": "a", "gesture": {"stride": {"factor": 3}}})"),
            "angry.json: /gesture/stride/factor: expected a number in [0.5, 2], got 3");
  EXPECT_EQ(errorOf(R"({"name": "a", "locomotion": {"trunk": {"flexion_deg": "far"}}})"),
            "angry.json: /locomotion/trunk/flexion_deg: expected a number in [-45, 45], got "
            "string \"far\"");
  EXPECT_EQ(errorOf(R"({"name": "a", "locomotion": 1})"),
            "angry.json: /locomotion: expected an object, got number 1");
  // Texts are the base's alone, and sections do not nest.
  EXPECT_EQ(errorOf(R"({"name": "a", "locomotion": {"name": "b"}})"),
            "angry.json: /locomotion/name: unknown key");
  EXPECT_EQ(errorOf(R"({"name": "a", "locomotion": {"gesture": {}}})"),
            "angry.json: /locomotion/gesture: unknown key; did you mean 'posture'?");
  EXPECT_EQ(errorOf(R"({"name": "a", "locomtion": {}})"),
            "angry.json: /locomtion: unknown key; did you mean 'locomotion'?");
  // The acting keys are strict like every other.
  EXPECT_EQ(errorOf(R"({"name": "a", "arms": {"elbow_flex_deg": 5}})"),
            "angry.json: /arms/elbow_flex_deg: unknown key; did you mean 'elbow_flexion_deg'?");
  EXPECT_EQ(errorOf(R"({"name": "a", "shoulders": {"elevation_deg": 31}})"),
            "angry.json: /shoulders/elevation_deg: expected a number in [-30, 30], got 31");
}

TEST(ProfileSections, ActingKeysHaveTheirIdentityAndIntensityRule) {
  struct Expected {
    const char* path;
    IntensityRule rule;
    double identity;
  };
  const Expected expected[] = {{"/trunk/flexion_deg", IntensityRule::linear, 0.0},
                               {"/arms/elbow_flexion_deg", IntensityRule::linear, 0.0},
                               {"/arms/abduction_deg", IntensityRule::linear, 0.0},
                               {"/shoulders/elevation_deg", IntensityRule::linear, 0.0},
                               {"/shoulders/protraction_deg", IntensityRule::linear, 0.0},
                               {"/stride/factor", IntensityRule::power, 1.0}};
  const EmotionProfile identity;
  for (const Expected& e : expected) {
    const ProfileKey* key = findProfileKey(e.path);
    ASSERT_NE(key, nullptr) << e.path;
    EXPECT_EQ(key->rule, e.rule) << e.path;
    EXPECT_EQ(key->get(identity), e.identity) << e.path;
  }
}

TEST(ProfileSections, IntensityScalesTheBaseAndEverySectionFromTheIdentity) {
  const Result<EmotionProfile> p = parseEmotionProfile(kSectioned, "angry.json");
  ASSERT_TRUE(p.ok());
  const EmotionProfile none = scaleIntensity(*p, 0.0);
  const EmotionProfile twice = scaleIntensity(*p, 2.0);
  const EmotionProfile noneWalk = profileForAction(none, ActionClass::locomotion);
  EXPECT_DOUBLE_EQ(noneWalk.acting.stride_factor, 1.0);
  EXPECT_DOUBLE_EQ(noneWalk.acting.trunk_flexion_deg, 0.0);
  EXPECT_DOUBLE_EQ(noneWalk.range.scale_A, 1.0);
  EXPECT_DOUBLE_EQ(noneWalk.posture[PostureGroup::head].pitch_deg, 0.0);
  const EmotionProfile twiceWalk = profileForAction(twice, ActionClass::locomotion);
  EXPECT_NEAR(twiceWalk.acting.stride_factor, 1.28 * 1.28, 1e-12);
  EXPECT_DOUBLE_EQ(twiceWalk.acting.trunk_flexion_deg, 26.0);
  EXPECT_NEAR(profileForAction(twice, ActionClass::gesture).range.scale_A, 0.09, 1e-12);
  // Scaling after resolving gives the same as before.
  EXPECT_NEAR(
      scaleIntensity(profileForAction(*p, ActionClass::locomotion), 2.0).acting.stride_factor,
      twiceWalk.acting.stride_factor, 1e-12);
}

} // namespace
} // namespace emotionize
