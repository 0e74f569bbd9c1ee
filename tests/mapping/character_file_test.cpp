#include <filesystem>
#include <fstream>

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

TEST(CharacterFile, SettingsMergeStarAndOwnEntryFieldByField) {
  const Result<CharacterFile> file = parse(R"({"animations": {
      "*": {"main_effector": "head", "period_boundaries_s": [0.2],
            "effector_targets": [{"effector": "leftHand", "source_time_s": 0.4}]},
      "walk": {"period_boundaries_s": [0.5, 1.0]},
      "wave": {"main_effector": "rightHand",
               "effector_targets": [{"effector": "rightHand", "source_time_s": 0.7}]}}})");
  ASSERT_TRUE(file.ok()) << file.error().message();
  const AnimationSettings walk = settingsFor(*file, "walk");
  EXPECT_EQ(walk.main_effector, Role::head) << "from \"*\": walk does not set it";
  EXPECT_EQ(walk.period_boundaries_s, (std::vector<double>{0.5, 1.0})) << "walk's own";
  ASSERT_EQ(walk.effector_targets.size(), 1U);
  EXPECT_EQ(walk.effector_targets[0].effector, Role::leftHand) << "from \"*\"";
  const AnimationSettings wave = settingsFor(*file, "wave");
  EXPECT_EQ(wave.main_effector, Role::rightHand);
  EXPECT_EQ(wave.period_boundaries_s, (std::vector<double>{0.2}));
  ASSERT_EQ(wave.effector_targets.size(), 1U);
  EXPECT_EQ(wave.effector_targets[0].effector, Role::rightHand);
  const AnimationSettings other = settingsFor(*file, "run");
  EXPECT_EQ(other.main_effector, Role::head);
  EXPECT_EQ(other.period_boundaries_s, (std::vector<double>{0.2}));
  EXPECT_FALSE(walk.keep_path.has_value());
  const AnimationSettings none = settingsFor(CharacterFile{}, "walk");
  EXPECT_FALSE(none.main_effector.has_value());
  EXPECT_TRUE(none.period_boundaries_s.empty());
  EXPECT_TRUE(none.effector_targets.empty());
}

TEST(CharacterFile, MapFileWinsOverTheCharacterFilesMapping) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "emotionize-character-and-map";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "actor.json")
      << R"({"mapping": {"hips": "pelvis"}, "animations": {"*": {"main_effector": "head"}}})";
  std::ofstream(folder / "rig.json") << R"({"hips": "root"})";
  const Result<CharacterFile> both =
      readCharacterAndMap(folder / "actor.json", folder / "rig.json");
  ASSERT_TRUE(both.ok()) << both.error().message();
  EXPECT_EQ(both->mapping.joints.at(Role::hips), "root");
  EXPECT_EQ(both->animations.at("*").main_effector, Role::head) << "the settings stay";
  const Result<CharacterFile> character = readCharacterAndMap(folder / "actor.json", {});
  ASSERT_TRUE(character.ok()) << character.error().message();
  EXPECT_EQ(character->mapping.joints.at(Role::hips), "pelvis");
  const Result<CharacterFile> map = readCharacterAndMap({}, folder / "rig.json");
  ASSERT_TRUE(map.ok()) << map.error().message();
  EXPECT_EQ(map->mapping.joints.at(Role::hips), "root");
  EXPECT_TRUE(map->animations.empty());
  const Result<CharacterFile> missing = readCharacterAndMap(folder / "actor.json", folder / "no");
  EXPECT_FALSE(missing.ok()) << "a bad --map fails even with a good character file";
  std::filesystem::remove_all(folder);
}

struct BadCase {
  const char* text;
  const char* message;
};

TEST(CharacterFile, KeepPathComesFromTheOwnEntryElseStar) {
  const Result<CharacterFile> file = parse(R"({"animations": {
      "*": {"keep_path": true}, "run": {"keep_path": false}}})");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(settingsFor(*file, "walk").keep_path, true);
  EXPECT_EQ(settingsFor(*file, "run").keep_path, false);
}

TEST(CharacterFile, StrictErrorsNameTheJsonPath) {
  const BadCase cases[] = {
      {R"({"maping": {}})", "hero.json: /maping: unknown key; expected one of mapping, animations"},
      {R"({"mapping": {"leftHnd": "x"}})", "hero.json: /mapping/leftHnd: unknown role; expected"},
      {R"({"animations": {"Walk": {"main_efector": "rightHand"}}})",
       "hero.json: /animations/Walk/main_efector: unknown key; expected one of main_effector, "
       "period_boundaries_s, effector_targets, keep_path"},
      {R"({"animations": {"*": {"keep_path": "yes"}}})",
       "hero.json: /animations/*/keep_path: expected true or false"},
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
