// The typed results of the stages as report JSON: ratios, differences and the fixed decimals
// the report gives them (pipeline/report_json.hpp).

#include <gtest/gtest.h>

#include "pipeline/report_json.hpp"

namespace emotionize {
namespace {

TEST(ReportJson, MeasurementsGiveRatiosAndChanges) {
  ClipMeasurements before;
  before.duration_s = 2.0;
  before.effector_speed_mps = 1.0;
  before.range_amplitude_deg = {10.0, 0.0, 4.0};
  before.head_pitch_deg = 5.0;
  ClipMeasurements after = before;
  after.duration_s = 3.0;
  after.range_amplitude_deg = {12.0, 1.0, 4.0};
  after.head_pitch_deg = 17.5;
  const auto json = measuredToJson(before, after);
  EXPECT_DOUBLE_EQ(json["tempo"]["ratio"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(json["range"]["A"]["ratio"].get<double>(), 1.2);
  EXPECT_TRUE(json["range"]["B"]["ratio"].is_null()); // nothing to compare against
  EXPECT_DOUBLE_EQ(json["posture"]["head_pitch_deg"]["change"].get<double>(), 12.5);
}

TEST(ReportJson, RoundsEachQuantityToItsDecimals) {
  EmotionSummary summary;
  summary.duration_before_s = 1.234567;
  summary.periods.push_back({PeriodCategory::outgoing, 0.0, 0.123456, 0.0, 0.0, std::nullopt});
  const auto json = emotionToJson("walk.sad.glb", "walk_sad", summary, std::nullopt, std::nullopt,
                                  FeatureVector{});
  EXPECT_DOUBLE_EQ(json["duration_s"]["before"].get<double>(), 1.2346);
  EXPECT_DOUBLE_EQ(json["periods"][0]["source_end_s"].get<double>(), 0.1235);
  EXPECT_TRUE(json["periods"][0]["time_factor"].is_null()) << "no output length";
  EXPECT_FALSE(json.contains("constraints")) << "not asked for";

  ConstraintResult constraints;
  constraints.mean_drift = {0.12345, 1.23456, 0.0};
  ContactOutcome contact;
  contact.held = HeldContact{0, 4, {0.30249, 38.4051, 0.3}, 0.0004, 15.0814, 0.0};
  constraints.contacts.push_back(contact);
  ContactOutcome skipped;
  skipped.not_held = "no leg";
  constraints.contacts.push_back(skipped);
  const auto pass = constraintsToJson(constraints);
  EXPECT_DOUBLE_EQ(pass["mean_drift_cm"]["source"].get<double>(), 0.123);
  EXPECT_DOUBLE_EQ(pass["contacts"][0]["drift_cm"]["before"].get<double>(), 38.405);
  EXPECT_DOUBLE_EQ(pass["contacts"][0]["max_correction_deg"].get<double>(), 15.081);
  EXPECT_EQ(pass["contacts"][1]["not_held"], "no leg");
  EXPECT_FALSE(pass["contacts"][1].contains("drift_cm"));
  EXPECT_FALSE(pass.contains("hips_path_m")) << "no hips mapped";

  constraints.skipped = "the clip has no frames";
  const auto skippedPass = constraintsToJson(constraints);
  EXPECT_EQ(skippedPass.size(), 2U) << skippedPass.dump();
  EXPECT_EQ(skippedPass["skipped"], "the clip has no frames");
}

} // namespace
} // namespace emotionize

namespace emotionize {
namespace {

TEST(ReportJson, PerceptualGivesEveryFeatureItsChangeAndScaledChange) {
  FeatureVector change{};
  change[static_cast<size_t>(Feature::head_pitch)] = 2.0 * featureScale(Feature::head_pitch);
  const auto json = perceptualToJson(change);
  ASSERT_EQ(json.size(), static_cast<size_t>(kFeatureCount));
  EXPECT_NEAR(json["head_pitch"]["scaled"].get<double>(), 2.0, 1e-3);
  EXPECT_NEAR(json["head_pitch"]["change"].get<double>(), change[4], 1e-4);
  EXPECT_EQ(json["tempo"]["change"].get<double>(), 0.0);
  const auto entry =
      emotionToJson("w.glb", "w_sad", EmotionSummary{}, std::nullopt, std::nullopt, change);
  EXPECT_EQ(entry["perceptual"], json);
}

} // namespace
} // namespace emotionize
