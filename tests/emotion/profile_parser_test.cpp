#include <gtest/gtest.h>

#include "emotion/profile_parser.hpp"

namespace emotionize {
namespace {

std::string errorOf(const std::string& json) {
  const Result<EmotionProfile> result = parseEmotionProfile(json, "sad.json");
  return result.ok() ? "(parsed)" : result.error().message();
}

TEST(ProfileParser, ReadsEveryKindOfKey) {
  const Result<EmotionProfile> p = parseEmotionProfile(R"({
    "name": "sad", "description": "slow", "source": "thesis",
    "speed": {"tempo_factor": 0.8, "hold_factor": 0.5, "acceleration_sharpness": -0.5},
    "range": {"scale_B": 0.7, "bounce_scale": 0.6, "roles": {"head": 0.25}},
    "posture": {"head": {"pitch_deg": 12, "compensate_children": true},
                "upper_arms": {"roll_deg": -3}}
  })",
                                                       "sad.json");
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->name, "sad");
  EXPECT_EQ(p->description, "slow");
  EXPECT_EQ(p->source, "thesis");
  EXPECT_DOUBLE_EQ(p->speed.tempo_factor, 0.8);
  EXPECT_DOUBLE_EQ(p->speed.factorFor(PeriodCategory::hold), 0.5);
  EXPECT_DOUBLE_EQ(p->speed.factorFor(PeriodCategory::outgoing), 1.0);
  EXPECT_DOUBLE_EQ(p->speed.acceleration_sharpness, -0.5);
  EXPECT_DOUBLE_EQ(p->range.scaleFor(Role::leftUpperArm), 0.7);
  EXPECT_DOUBLE_EQ(p->range.scaleFor(Role::head), 0.25);
  EXPECT_DOUBLE_EQ(p->range.scaleFor(Role::neck), 1.0);
  EXPECT_DOUBLE_EQ(p->range.bounce_scale, 0.6);
  EXPECT_DOUBLE_EQ(p->posture[PostureGroup::head].pitch_deg, 12.0);
  EXPECT_TRUE(p->posture[PostureGroup::head].compensate_children);
  EXPECT_DOUBLE_EQ(p->posture[PostureGroup::upper_arms].roll_deg, -3.0);
  EXPECT_TRUE(p->posture[PostureGroup::spine].isIdentity());
}

TEST(ProfileParser, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(errorOf(R"({"name": "sad", "speed": {"tempo": 0.8}})"),
            "sad.json: /speed/tempo: unknown key; did you mean 'tempo_factor'?");
  EXPECT_EQ(errorOf(R"({"name": "sad", "range": {"scale_b": 0.8}})"),
            "sad.json: /range/scale_b: unknown key; did you mean 'scale_B'?");
  EXPECT_EQ(errorOf(R"({"name": "sad", "range": {"roles": {"leftUpperArn": 1}}})"),
            "sad.json: /range/roles/leftUpperArn: unknown key; did you mean 'leftUpperArm'?");
  EXPECT_EQ(errorOf(R"({"name": "sad", "posture": {"haed": {}}})"),
            "sad.json: /posture/haed: unknown key; did you mean 'head'?");
  EXPECT_EQ(errorOf(R"({"name": "sad", "colour": "blue"})"), "sad.json: /colour: unknown key");
}

TEST(ProfileParser, WrongTypesNameThePathAndTheExpectation) {
  EXPECT_EQ(errorOf(R"({"name": "sad", "speed": {"tempo_factor": "fast"}})"),
            "sad.json: /speed/tempo_factor: expected a number in [0.1, 4], got string \"fast\"");
  EXPECT_EQ(errorOf(R"({"name": "sad", "speed": 2})"),
            "sad.json: /speed: expected an object, got number 2");
  EXPECT_EQ(errorOf(R"({"name": 3})"), "sad.json: /name: expected a string, got number 3");
  EXPECT_EQ(errorOf(R"({"name": "sad", "posture": {"head": {"compensate_children": 1}}})"),
            "sad.json: /posture/head/compensate_children: expected true or false, got number 1");
  EXPECT_EQ(errorOf(R"([1, 2])"), "sad.json: /: expected an object, got array [1,2]");
}

TEST(ProfileParser, OutOfRangeIsAnErrorNeverClamped) {
  EXPECT_EQ(errorOf(R"({"name": "sad", "range": {"scale_B": 7}})"),
            "sad.json: /range/scale_B: expected a number in [0, 4], got 7");
  EXPECT_EQ(errorOf(R"({"name": "sad", "speed": {"acceleration_sharpness": -1.5}})"),
            "sad.json: /speed/acceleration_sharpness: expected a number in [-1, 1], got -1.5");
  EXPECT_EQ(errorOf(R"({"name": "sad", "posture": {"neck": {"pitch_deg": 61}}})"),
            "sad.json: /posture/neck/pitch_deg: expected a number in [-60, 60], got 61");
}

TEST(ProfileParser, MissingNameAndSyntaxErrors) {
  EXPECT_EQ(errorOf(R"({"description": "x"})"), "sad.json: /name: missing required key");
  const std::string syntax =
      errorOf("{\n  \"name\": \"sad\",\n  \"speed\": {\"tempo_factor\": }\n}");
  EXPECT_EQ(syntax.rfind("sad.json: invalid JSON: parse error at line 3, column 29", 0), 0U)
      << syntax;
  EXPECT_NE(syntax.find("invalid JSON"), std::string::npos) << syntax;
}

TEST(ProfileIntensity, ScalesEveryParameterFromTheIdentity) {
  EmotionProfile p;
  p.speed.tempo_factor = 0.5;
  p.speed.acceleration_sharpness = -0.4;
  p.range.scale_A = 1.5;
  p.range.role_scale[static_cast<int>(Role::head)] = 0.8;
  p.posture[PostureGroup::head].pitch_deg = 10.0;
  p.posture[PostureGroup::head].compensate_children = true;

  const EmotionProfile zero = scaleIntensity(p, 0.0);
  EXPECT_DOUBLE_EQ(zero.speed.tempo_factor, 1.0);
  EXPECT_DOUBLE_EQ(zero.speed.acceleration_sharpness, 0.0);
  EXPECT_DOUBLE_EQ(zero.range.scale_A, 1.0);
  EXPECT_DOUBLE_EQ(zero.range.scaleFor(Role::head), 1.0);
  EXPECT_TRUE(zero.posture[PostureGroup::head].isIdentity());

  const EmotionProfile same = scaleIntensity(p, 1.0);
  EXPECT_DOUBLE_EQ(same.speed.tempo_factor, 0.5);
  EXPECT_DOUBLE_EQ(same.posture[PostureGroup::head].pitch_deg, 10.0);

  const EmotionProfile twice = scaleIntensity(p, 2.0);
  EXPECT_DOUBLE_EQ(twice.speed.tempo_factor, 0.25);
  EXPECT_DOUBLE_EQ(twice.speed.acceleration_sharpness, -0.8);
  EXPECT_DOUBLE_EQ(twice.range.scale_A, 2.25);
  EXPECT_DOUBLE_EQ(twice.range.scaleFor(Role::head), 0.64);
  EXPECT_DOUBLE_EQ(twice.posture[PostureGroup::head].pitch_deg, 20.0);
  EXPECT_TRUE(twice.posture[PostureGroup::head].compensate_children);
}

} // namespace
} // namespace emotionize
