// Writing a profile (analysis/profile_json.hpp) keeps its per-class sections: what is written
// parses back to the same base and sections.

#include <gtest/gtest.h>

#include "analysis/profile_json.hpp"
#include "emotion/profile_parser.hpp"

namespace emotionize {
namespace {

TEST(ProfileJsonSections, SectionsRoundTrip) {
  EmotionProfile p;
  p.name = "angry";
  p.acting.trunk_flexion_deg = 3.0;
  p.section(ActionClass::locomotion) = {
      true, {{"/stride/factor", 1.284}, {"/trunk/flexion_deg", 13.0}}, {}};
  p.section(ActionClass::gesture) = {
      true, {{"/range/scale_A", 0.25}}, {{"/posture/head/compensate_children", true}}};
  Result<EmotionProfile> back = parseEmotionProfile(formatProfile(p), "written.json");
  ASSERT_TRUE(back.ok()) << back.error().message() << "\n" << formatProfile(p);
  EXPECT_DOUBLE_EQ(back->acting.trunk_flexion_deg, 3.0);
  for (const ActionClass action : {ActionClass::locomotion, ActionClass::gesture}) {
    EXPECT_TRUE(back->section(action).present);
    EXPECT_EQ(back->section(action).numbers, p.section(action).numbers);
    EXPECT_EQ(back->section(action).flags, p.section(action).flags);
  }
  // A profile without sections writes none.
  EmotionProfile plain;
  plain.name = "plain";
  EXPECT_EQ(formatProfile(plain).find("locomotion"), std::string::npos);
}

} // namespace
} // namespace emotionize
