#include <gtest/gtest.h>

#include <fstream>

#include "emotion/library.hpp"
#include "emotion/profile_schema.hpp"

namespace emotionize {
namespace {

TEST(Library, ShipsTheFourEmotionsWithDescriptions) {
  const std::vector<ShippedEmotion> shipped = listShippedEmotions();
  std::vector<std::string> names;
  for (const ShippedEmotion& e : shipped) {
    names.push_back(e.name);
    EXPECT_FALSE(e.description.empty()) << e.name;
    EXPECT_EQ(e.description.rfind("invalid", 0), std::string::npos) << e.description;
  }
  for (const char* expected : {"angry", "happy", "neutral", "sad"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

TEST(Library, EveryShippedProfileParsesAndNamesItself) {
  for (const ShippedEmotion& e : listShippedEmotions()) {
    const Result<EmotionProfile> profile = loadEmotion(e.name);
    ASSERT_TRUE(profile.ok()) << profile.error().message();
    EXPECT_EQ(profile->name, e.name);
    EXPECT_FALSE(profile->source.empty()) << e.name;
    EXPECT_EQ(profile->file, e.path);
  }
}

TEST(Library, NeutralIsTheIdentity) {
  const Result<EmotionProfile> neutral = loadEmotion("neutral");
  ASSERT_TRUE(neutral.ok()) << neutral.error().message();
  const EmotionProfile identity;
  for (const ProfileKey& key : profileSchema()) {
    if (key.kind == KeyKind::number) {
      EXPECT_EQ(key.get(*neutral), key.get(identity)) << key.path;
    }
  }
}

// The hand-set thesis-strength profiles (emotions/thesis/) encode the thesis's findings.
TEST(Library, ThesisProfilesFollowTheThesisDirections) {
  const std::filesystem::path thesis = shippedEmotionsDir() / "thesis";
  const auto sad = loadEmotion((thesis / "sad.json").string());
  const auto angry = loadEmotion((thesis / "angry.json").string());
  const auto happy = loadEmotion((thesis / "happy.json").string());
  ASSERT_TRUE(sad.ok() && angry.ok() && happy.ok());
  EXPECT_LT(sad->speed.tempo_factor, 1.0);
  EXPECT_LT(sad->speed.acceleration_sharpness, 0.0);
  EXPECT_LT(sad->range.scale_B, std::min(sad->range.scale_A, sad->range.scale_C));
  EXPECT_GT(sad->posture[PostureGroup::head].pitch_deg, 0.0);
  EXPECT_GT(angry->speed.tempo_factor, 1.0);
  EXPECT_GT(angry->speed.acceleration_sharpness, 0.0);
  EXPECT_GT(angry->speed.outgoing_factor, angry->speed.incoming_factor);
  EXPECT_GT(angry->range.scale_B, 1.0);
  EXPECT_GT(happy->speed.tempo_factor, 1.0);
  EXPECT_GT(happy->range.scale_A, std::max(happy->range.scale_B, happy->range.scale_C));
  EXPECT_LT(happy->posture[PostureGroup::head].pitch_deg, 0.0);
}

// The shipped profiles are calibrated on acted takes (scripts/calibrate); they keep what the
// data shows clearly: sad much slower and smaller with the head bent far forward, angry faster
// with bigger shoulder and thigh swings, happy with larger swings.
TEST(Library, CalibratedProfilesKeepTheClearDirectionsOfTheData) {
  const auto sad = loadEmotion("sad");
  const auto angry = loadEmotion("angry");
  const auto happy = loadEmotion("happy");
  ASSERT_TRUE(sad.ok() && angry.ok() && happy.ok());
  EXPECT_LT(sad->speed.tempo_factor, 0.9);
  EXPECT_LT(sad->range.scale_B, 0.7);
  EXPECT_GT(sad->posture[PostureGroup::head].pitch_deg, 10.0);
  EXPECT_GT(angry->speed.tempo_factor, 1.2);
  EXPECT_GT(angry->range.scale_B, 1.2);
  EXPECT_GT(happy->range.scale_A, 1.2);
  EXPECT_NE(sad->source.find("CC BY-NC 4.0"), std::string::npos);
  EXPECT_NE(sad->source.find("arXiv:2306.08861"), std::string::npos);
}

TEST(Library, UnknownNameSuggestsAndListsTheShippedOnes) {
  const Result<EmotionProfile> typo = loadEmotion("sda");
  ASSERT_FALSE(typo.ok());
  EXPECT_EQ(typo.error().message(),
            "--emotion: unknown emotion 'sda'; did you mean 'sad'? (shipped: angry, happy, "
            "neutral, sad; or give a path to a profile .json)");
}

TEST(Library, LoadsAUserProfileByPathAndNamesItInErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "emotionize_library_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "proud.json";
  std::ofstream(good) << R"({"name": "proud", "posture": {"head": {"pitch_deg": -10}}})";
  const Result<EmotionProfile> proud = loadEmotion(good.string());
  ASSERT_TRUE(proud.ok()) << proud.error().message();
  EXPECT_EQ(proud->name, "proud");
  EXPECT_DOUBLE_EQ(proud->posture[PostureGroup::head].pitch_deg, -10.0);

  const auto bad = dir / "bad.json";
  std::ofstream(bad) << R"({"name": "bad", "range": {"scale_B": 7}})";
  const Result<EmotionProfile> broken = loadEmotion(bad.string());
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().message(),
            bad.string() + ": /range/scale_B: expected a number in [0, 4], got 7");

  const Result<EmotionProfile> missing = loadEmotion((dir / "none.json").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(),
            (dir / "none.json").string() + ": cannot open the file: No such file or directory");
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace emotionize
