// The segmentation part of the report: names, frames and times in the clip's time base.

#include <gtest/gtest.h>

#include "segment/segmentation_json.hpp"
#include "segment/synthetic_body.hpp"

namespace emotionize {
namespace {

TEST(SegmentationJson, FramesTimesAndNames) {
  test::SyntheticBody body = test::standingBody(20.0, 41);
  body.clip.start_time_s = 0.5;
  Segmentation s;
  s.main_effector = Role::leftHand;
  s.main_effector_joint = body.clip.skeleton.find("Hand_L");
  s.periods = {{0, 10, PeriodCategory::outgoing, 1.5F, 0.25F},
               {10, 40, PeriodCategory::hold, 0.05F, 0.01F}};
  s.contacts = {{Side::right, 4, 12}};
  const nlohmann::ordered_json json = segmentationToJson(s, body.clip);

  EXPECT_EQ(json["main_effector"]["role"], "leftHand");
  EXPECT_EQ(json["main_effector"]["joint"], "Hand_L");
  ASSERT_EQ(json["periods"].size(), 2U);
  EXPECT_EQ(json["periods"][0]["category"], "outgoing");
  EXPECT_EQ(json["periods"][1]["category"], "hold");
  EXPECT_EQ(json["periods"][1]["start_frame"], 10);
  EXPECT_DOUBLE_EQ(json["periods"][1]["start_s"].get<double>(), 1.0); // 0.5 + 10 / 20
  EXPECT_DOUBLE_EQ(json["periods"][1]["end_s"].get<double>(), 2.5);
  EXPECT_FLOAT_EQ(json["periods"][0]["peak_speed_mps"].get<float>(), 1.5F);
  EXPECT_FLOAT_EQ(json["periods"][0]["path_length_m"].get<float>(), 0.25F);
  ASSERT_EQ(json["foot_contacts"].size(), 1U);
  EXPECT_EQ(json["foot_contacts"][0]["side"], "right");
  EXPECT_EQ(json["foot_contacts"][0]["end_frame"], 12);
  EXPECT_DOUBLE_EQ(json["foot_contacts"][0]["start_s"].get<double>(), 0.7);
}

TEST(SegmentationJson, UnmappedEffectorHasANullJoint) {
  const test::SyntheticBody body = test::standingBody(30.0, 2);
  Segmentation s;
  s.periods = {{0, 1, PeriodCategory::hold, 0.0F, 0.0F}};
  const nlohmann::ordered_json json = segmentationToJson(s, body.clip);
  EXPECT_TRUE(json["main_effector"]["joint"].is_null());
  EXPECT_TRUE(json["foot_contacts"].is_array());
  EXPECT_TRUE(json["foot_contacts"].empty());
}

} // namespace
} // namespace emotionize
