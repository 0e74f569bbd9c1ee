// The report document: schema validity (ajv via scripts/validate-report.mjs), key order and
// byte-stable formatting.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emotion/prepared_clip.hpp"
#include "io/bvh_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "mapping/mapping_json.hpp"
#include "modify/synthetic_humanoid.hpp"
#include "pipeline/quality_json.hpp"
#include "pipeline/report.hpp"
#include "segment/segmenter.hpp"
#include "segment/synthetic_body.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

using test::CommandResult;

// Writes `text` to a fresh file in the test's temporary folder and validates it with ajv.
CommandResult validate(const std::string& text, const std::string& name) {
  const fs::path file = fs::path(::testing::TempDir()) / name;
  std::ofstream(file) << text;
  const fs::path script = test::sourceDir() / "scripts" / "validate-report.mjs";
  return test::runCommand("node '" + script.string() + "' '" + file.string() + "'");
}

bool ajvInstalled() {
  return fs::exists(test::sourceDir() / "node_modules" / "ajv");
}

#define EMOTIONIZE_REQUIRE_AJV()                                                                   \
  ASSERT_TRUE(ajvInstalled()) << "node_modules/ajv is missing: run `npm ci` in "                   \
                              << test::sourceDir() << " to install the report validator"

// A swinging right arm with a 1.2 s period, segmented, with the synthetic mapping, and a
// slower, smaller variant of it with its constraint pass.
struct SyntheticReport {
  test::SyntheticBody body = test::standingBody(30.0, 121);
  Segmentation segmentation;
  ordered_json report;

  SyntheticReport() {
    const int arm = body.mapping.joint(Role::rightUpperArm);
    test::animateAboutX(body.clip, arm,
                        [](double t) { return 0.6 * std::sin(2.0 * test::kPi * t / 1.2) - 0.3; });
    body.clip.name = "swing";
    segmentation = segmentClip(body.clip, body.mapping, {});
    Result<PreparedClip> prepared = prepareClip(body.clip, body.mapping, segmentation);
    EXPECT_TRUE(prepared.ok()) << prepared.error().message();
    EmotionProfile sad;
    sad.name = "sad";
    sad.speed.tempo_factor = 0.8;
    sad.range.scale_A = 0.7;
    Result<EmotionResult> variant = applyEmotion(*prepared, sad, {});
    EXPECT_TRUE(variant.ok()) << variant.error().message();
    ConstraintResult constraints =
        applyConstraints(variant->clip, body.clip, variant->warp, body.mapping, segmentation,
                         {{Role::rightHand, 0.6, true, false}, {Role::head, 0.6, true, false}});
    ReportEmotion emotion{
        "sad", "swing.sad.glb", "Swing_sad", variant->summary, std::move(constraints), {}};
    report = buildReport("clips/Swing.BVH", mappingToJson(body.mapping, body.clip.skeleton),
                         {{&body.clip, &segmentation, {emotion}}});
  }
};

std::vector<std::string> keys(const ordered_json& object) {
  std::vector<std::string> out;
  for (const auto& [key, value] : object.items()) {
    out.push_back(key);
  }
  return out;
}

TEST(Report, SyntheticReportValidatesAgainstTheSchema) {
  EMOTIONIZE_REQUIRE_AJV();
  const SyntheticReport r;
  const CommandResult result = validate(formatReport(r.report), "synthetic.report.json");
  EXPECT_EQ(result.exit_code, 0) << result.output;
}

TEST(Report, SchemaRejectsAnUnknownCategoryAndAMissingKey) {
  EMOTIONIZE_REQUIRE_AJV();
  SyntheticReport r;
  r.report["animations"][0]["periods"][0]["category"] = "sideways";
  r.report["animations"][0].erase("fps");
  const CommandResult result = validate(formatReport(r.report), "broken.report.json");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("/animations/0/periods/0/category"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("fps"), std::string::npos) << result.output;
}

TEST(Report, SharedWalkReportValidatesAgainstTheSchema) {
  const std::string walk = "bandai-namco/calibration/dataset-1_walk_normal_001.bvh";
  EMOTIONIZE_REQUIRE_SHARED(walk);
  EMOTIONIZE_REQUIRE_AJV();
  Result<MotionFile> file = readBvh(test::sharedData(walk), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Clip& clip = file->clips.front();
  Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  const Segmentation segmentation = segmentClip(clip, *mapping, {});
  const ordered_json report =
      buildReport(file->path, mappingToJson(*mapping, clip.skeleton), {{&clip, &segmentation}});
  EXPECT_EQ(report["animations"][0]["foot_contacts"].size(), 13U);
  const CommandResult result = validate(formatReport(report), "walk.report.json");
  EXPECT_EQ(result.exit_code, 0) << result.output;
}

TEST(Report, KeysComeInTheDocumentedOrder) {
  const SyntheticReport r;
  EXPECT_EQ(keys(r.report), (std::vector<std::string>{"schema", "input", "mapping", "animations"}));
  EXPECT_EQ(r.report["schema"], "emotionize-report/1");
  EXPECT_EQ(r.report["input"]["path"], "clips/Swing.BVH");
  EXPECT_EQ(r.report["input"]["format"], "bvh");
  const ordered_json& animation = r.report["animations"][0];
  EXPECT_EQ(keys(animation), (std::vector<std::string>{"name", "fps", "frames", "duration_s",
                                                       "start_s", "main_effector", "periods",
                                                       "foot_contacts", "action", "emotions"}));
  EXPECT_EQ(keys(animation["periods"][0]),
            (std::vector<std::string>{"start_frame", "end_frame", "start_s", "end_s", "category",
                                      "peak_speed_mps", "path_length_m"}));
  EXPECT_EQ(keys(animation["foot_contacts"][0]),
            (std::vector<std::string>{"side", "start_frame", "end_frame", "start_s", "end_s"}));
  EXPECT_EQ(animation["main_effector"]["role"], "rightHand");
  EXPECT_EQ(animation["main_effector"]["joint"], "Hand_R");
  const ordered_json& sad = animation["emotions"]["sad"];
  EXPECT_EQ(keys(sad), (std::vector<std::string>{"output", "animation", "profile", "intensity",
                                                 "domains", "fps", "duration_s", "periods",
                                                 "measured", "constraints", "perceptual"}));
  EXPECT_EQ(sad["output"], "swing.sad.glb");
  EXPECT_EQ(
      keys(sad["constraints"]),
      (std::vector<std::string>{"enabled", "blend_frames", "effector_targets", "contact_count",
                                "mean_drift_cm", "hips_path_m", "contacts"}));
  EXPECT_TRUE(sad["constraints"]["effector_targets"][0].contains("output_frame"));
  EXPECT_TRUE(sad["constraints"]["effector_targets"][1].contains("skipped"));
  EXPECT_EQ(animation["frames"], 121);
  EXPECT_EQ(animation["periods"].size(), r.segmentation.periods.size());
}

TEST(Report, FormattingIsStableAndRoundsToSixSignificantDigits) {
  const SyntheticReport r;
  const std::string text = formatReport(r.report);
  EXPECT_EQ(text, formatReport(r.report));
  EXPECT_EQ(text, formatReport(ordered_json::parse(text))) << "reading back changes nothing";
  EXPECT_EQ(text.back(), '\n');

  const ordered_json numbers = {{"third", 1.0 / 3.0},
                                {"big", 123456789.0},
                                {"count", 7},
                                {"tiny", 1.23456789e-7},
                                {"negative_zero", -0.0}};
  EXPECT_EQ(formatReport(numbers), "{\n"
                                   "  \"third\": 0.333333,\n"
                                   "  \"big\": 123457000.0,\n"
                                   "  \"count\": 7,\n"
                                   "  \"tiny\": 1.23457e-07,\n"
                                   "  \"negative_zero\": 0.0\n"
                                   "}\n");
}

// The rounding goes through to_chars/from_chars; it must give the double that printf's "%.6g"
// text read back by strtod gives, for every magnitude and for the halfway cases in between.
TEST(Report, RoundingMatchesPrintfReadBackByStrtod) {
  std::uint64_t state = 12345;
  std::vector<double> values = {
      0.1234565, 1.0000005, 9.9999950, 999999.5, 1e-300, 5e-324, 1.7976931348623157e308, -2.5e-7};
  for (int i = 0; i < 2000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double mantissa = static_cast<double>(state >> 11) / 9007199254740992.0;
    values.push_back((i % 2 == 0 ? 1.0 : -1.0) * std::ldexp(0.5 + mantissa, i % 400 - 200));
  }
  for (const double x : values) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    const ordered_json expected = {{"x", std::strtod(text, nullptr)}};
    EXPECT_EQ(formatReport({{"x", x}}), expected.dump(2) + "\n") << text;
  }
}

TEST(Report, PeriodTimesFollowTheClipsTimeBase) {
  SyntheticReport r;
  r.body.clip.start_time_s = 1.5;
  const ordered_json report = buildReport("a.glb", ordered_json::object(),
                                          {{&r.body.clip, &r.segmentation}, {nullptr, nullptr}});
  ASSERT_EQ(report["animations"].size(), 1U) << "entries without a clip are skipped";
  const ordered_json& period = report["animations"][0]["periods"][1];
  EXPECT_DOUBLE_EQ(period["start_s"].get<double>(),
                   1.5 + r.segmentation.periods[1].start_frame / 30.0);
  EXPECT_EQ(report["input"]["format"], "glb");
}

// A quality section (pipeline/quality_json.hpp) of a variant with a knee past straight: its
// numbers and breach validate against the schema's #/$defs/quality; a misspelt check does not.
TEST(Report, QualitySectionValidatesAgainstTheSchema) {
  EMOTIONIZE_REQUIRE_AJV();
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  Clip output = h.clip;
  output.local(20, h.mapping.joint(Role::leftLowerLeg)).rotation = test::aboutX(-15.0F);
  output.makeHemisphereContinuous();
  const MotionQuality quality = measureMotionQuality(h.clip, output, {}, h.mapping, h.segmentation);
  SyntheticReport r;
  ordered_json& sad = r.report["animations"][0]["emotions"]["sad"];
  sad["quality"] = qualityToJson(quality);
  EXPECT_EQ(keys(sad["quality"]),
            (std::vector<std::string>{"breaches", "joints", "hips_horizontal_speed", "hinges",
                                      "knee_turn", "penetration", "slide", "warp_rate", "loop"}));
  ASSERT_FALSE(sad["quality"]["breaches"].empty());
  EXPECT_EQ(sad["quality"]["breaches"][0]["check"], "angular_speed");
  EXPECT_NEAR(sad["quality"]["hinges"]["leftLowerLeg"]["beyond_deg"].get<double>(), 15.0, 0.1);
  const CommandResult valid = validate(formatReport(r.report), "quality.report.json");
  EXPECT_EQ(valid.exit_code, 0) << valid.output;
  sad["quality"]["breaches"][0]["check"] = "lurch";
  const CommandResult invalid = validate(formatReport(r.report), "bad-quality.report.json");
  EXPECT_EQ(invalid.exit_code, 1) << invalid.output;
  EXPECT_NE(invalid.output.find("/emotions/sad/quality/breaches/0/check"), std::string::npos)
      << invalid.output;
}

} // namespace
} // namespace emotionize
