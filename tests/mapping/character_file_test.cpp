#include <gtest/gtest.h>

#include "mapping/character_file.hpp"

namespace emotionize {
namespace {

Result<CharacterFile> parse(const char* text) {
  return characterFileFromJson(nlohmann::json::parse(text), "hero.json");
}

TEST(CharacterFile, ReadsMappingAndAnimationSettings) {
  const Result<CharacterFile> file = parse(R"({
    "mapping": {"hips": "pelvis", "leftHand": "hand_L"},
    "animations": {
      "*": {"main_effector": "rightHand"},
      "Walk": {"period_boundaries_s": [0.5, 1.1, 1.6],
               "effector_targets": [{"effector": "leftFoot", "source_time_s": 1.2,
                                     "orientation": true}]}
    }})");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->mapping.joints.at(Role::hips), "pelvis");
  EXPECT_EQ(file->mapping.joints.at(Role::leftHand), "hand_L");
  EXPECT_EQ(file->mapping.origin, "hero.json");
  EXPECT_EQ(file->mapping.pointer, "/mapping");
  EXPECT_EQ(file->animations.at("*").main_effector, Role::rightHand);
  const AnimationSettings& walk = file->animations.at("Walk");
  EXPECT_FALSE(walk.main_effector.has_value());
  EXPECT_EQ(walk.period_boundaries_s, (std::vector<double>{0.5, 1.1, 1.6}));
  ASSERT_EQ(walk.effector_targets.size(), 1U);
  EXPECT_EQ(walk.effector_targets[0].effector, Role::leftFoot);
  EXPECT_DOUBLE_EQ(walk.effector_targets[0].source_time_s, 1.2);
  EXPECT_TRUE(walk.effector_targets[0].position);
  EXPECT_TRUE(walk.effector_targets[0].orientation);
}

TEST(CharacterFile, EmptyObjectIsValid) {
  const Result<CharacterFile> file = parse("{}");
  ASSERT_TRUE(file.ok());
  EXPECT_TRUE(file->mapping.joints.empty());
  EXPECT_TRUE(file->animations.empty());
}

struct BadCase {
  const char* text;
  const char* message;
};

TEST(CharacterFile, StrictErrorsNameTheJsonPath) {
  const BadCase cases[] = {
      {R"({"maping": {}})", "hero.json: /maping: unknown key; expected one of mapping, animations"},
      {R"({"mapping": {"leftHnd": "x"}})", "hero.json: /mapping/leftHnd: unknown role; expected"},
      {R"({"animations": {"Walk": {"main_efector": "rightHand"}}})",
       "hero.json: /animations/Walk/main_efector: unknown key; expected one of main_effector, "
       "period_boundaries_s, effector_targets"},
      {R"({"animations": {"Walk": {"main_effector": "tail"}}})",
       "hero.json: /animations/Walk/main_effector: unknown role 'tail'"},
      {R"({"animations": {"a/b": {"period_boundaries_s": [1.0, 0.5]}}})",
       "hero.json: /animations/a~1b/period_boundaries_s/1: period boundaries must increase"},
      {R"({"animations": {"*": {"period_boundaries_s": [-1]}}})",
       "hero.json: /animations/*/period_boundaries_s/0: expected a time in seconds (a finite "
       "number >= 0)"},
      {R"({"animations": {"*": {"effector_targets": [{"effector": "leftHand"}]}}})",
       "hero.json: /animations/*/effector_targets/0: expected \"effector\" and \"source_time_s\""},
      {R"({"animations": {"*": {"effector_targets": [{"effector": "leftHand",
          "source_time_s": 1, "position": "yes"}]}}})",
       "hero.json: /animations/*/effector_targets/0/position: expected true or false"},
      {R"({"animations": {"*": {"effector_targets": [{"effector": "leftHand",
          "source_time_s": 1, "weight": 1}]}}})",
       "hero.json: /animations/*/effector_targets/0/weight: unknown key"},
      {R"({"animations": []})",
       "hero.json: /animations: expected an object from animation name (or \"*\") to settings"},
      {R"([])", "hero.json: /: expected an object"},
  };
  for (const BadCase& c : cases) {
    const Result<CharacterFile> file = parse(c.text);
    ASSERT_FALSE(file.ok()) << c.text;
    EXPECT_EQ(file.error().message().rfind(c.message, 0), 0U)
        << c.text << "\n  got: " << file.error().message();
  }
}

} // namespace
} // namespace emotionize
