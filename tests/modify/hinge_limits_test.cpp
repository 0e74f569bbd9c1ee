// Hinge limits (issue 12): range scaling about a period's mean must not carry a nearly straight
// knee or elbow past straight; the limit leaves the source's own flexions alone.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "emotion/prepared_clip.hpp"
#include "modify/chain.hpp"
#include "modify/hinge_limits.hpp"
#include "modify/range.hpp"
#include "modify/synthetic_humanoid.hpp"

namespace emotionize {
namespace {

using test::aboutX;
using test::syntheticHumanoid;

// The synthetic humanoid with its left knee swinging between 2 and 40 degrees of flexion and
// its right elbow between 1 and 21 (both nearly straight at one end of every swing).
test::SyntheticHumanoid nearlyStraightHinges() {
  test::SyntheticHumanoid h = syntheticHumanoid();
  const int shin = h.mapping.joint(Role::leftLowerLeg);
  const int forearm = h.mapping.joint(Role::rightLowerArm);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    const float c = std::cos(2.0F * 3.14159265F * static_cast<float>(k) / 30.0F);
    h.clip.local(k, shin).rotation = aboutX(21.0F + 19.0F * c); // the shin bends back
    h.clip.local(k, forearm).rotation = aboutX(-11.0F - 10.0F * c);
  }
  return h;
}

// Each hinge's flexion, degrees, at every frame, about the axis measured on `source`.
std::vector<std::vector<float>> flexions(const Clip& clip, const std::vector<HingeLimit>& limits) {
  std::vector<std::vector<float>> out(limits.size());
  for (int k = 0; k < clip.frameCount(); ++k) {
    const std::vector<Transform> model = modelPose(clip, k);
    for (size_t i = 0; i < limits.size(); ++i) {
      const IkChain& c = limits[i].chain;
      out[i].push_back(glm::degrees(hingeFlexion(
          model[c.upper].translation, model[c.lower].translation, model[c.end].translation,
          hingeAxisModel(limits[i].axis, model[c.lower].rotation))));
    }
  }
  return out;
}

TEST(HingeLimits, FindsTheBentHingesAndTheirSourceRange) {
  const auto h = nearlyStraightHinges();
  std::vector<HingeLimit> limits = measureHingeLimits(h.clip, h.mapping);
  // Every knee and elbow; the right knee and the left elbow, never bent, with the anatomical
  // axis (FindsTheAnatomicalAxisOfAHingeTheSourceBarelyBends).
  ASSERT_EQ(limits.size(), 4U);
  std::erase_if(limits, [](const HingeLimit& limit) {
    return limit.role == Role::rightLowerLeg || limit.role == Role::leftLowerArm;
  });
  ASSERT_EQ(limits.size(), 2U);
  EXPECT_EQ(limits[0].role, Role::leftLowerLeg);
  EXPECT_EQ(limits[1].role, Role::rightLowerArm);
  EXPECT_NEAR(glm::degrees(limits[0].source_min_rad), 2.0F, 0.01F);
  EXPECT_NEAR(glm::degrees(limits[0].source_max_rad), 40.0F, 0.01F);
  EXPECT_NEAR(glm::degrees(limits[1].source_min_rad), 1.0F, 0.01F);
  EXPECT_NEAR(glm::degrees(limits[1].source_max_rad), 21.0F, 0.01F);
  for (const HingeLimit& limit : limits) {
    EXPECT_EQ(limit.detached_end, -1);
    EXPECT_FLOAT_EQ(limit.axis.min_flexion_rad, 0.0F); // straight
    EXPECT_NEAR(glm::degrees(limit.axis.max_flexion_rad), 150.0F, 1e-3F);
  }
}

// The synthetic humanoid's right knee bending only between 0.5 and 4.5 degrees: too little for
// its own bend to define an axis (the Bandai Namco bye's knees).
test::SyntheticHumanoid barelyBentRightKnee() {
  test::SyntheticHumanoid h = syntheticHumanoid();
  const int shin = h.mapping.joint(Role::rightLowerLeg);
  for (int k = 0; k < h.clip.frameCount(); ++k) {
    const float c = std::cos(2.0F * 3.14159265F * static_cast<float>(k) / 30.0F);
    h.clip.local(k, shin).rotation = aboutX(2.5F + 2.0F * c);
  }
  return h;
}

TEST(HingeLimits, FindsTheAnatomicalAxisOfAHingeTheSourceBarelyBends) {
  const auto h = barelyBentRightKnee();
  const std::vector<HingeLimit> limits = measureHingeLimits(h.clip, h.mapping);
  const auto knee = std::find_if(limits.begin(), limits.end(), [](const HingeLimit& limit) {
    return limit.role == Role::rightLowerLeg;
  });
  ASSERT_NE(knee, limits.end());
  // A knee bends the shin back: about -right (+X for this character), in the shin's frame at
  // the first frame (turned 4.5 degrees about that same axis).
  EXPECT_NEAR(knee->axis.in_lower.x, 1.0F, 1e-5F);
  EXPECT_NEAR(glm::degrees(knee->source_min_rad), 0.5F, 0.01F);
  EXPECT_NEAR(glm::degrees(knee->source_max_rad), 4.5F, 0.01F);
  // The left elbow, never bent: +right (-X), the forearm bending forward.
  const auto elbow = std::find_if(limits.begin(), limits.end(), [](const HingeLimit& limit) {
    return limit.role == Role::leftLowerArm;
  });
  ASSERT_NE(elbow, limits.end());
  EXPECT_NEAR(elbow->axis.in_lower.x, -1.0F, 1e-5F);
}

TEST(HingeLimits, RangeTwoKeepsABarelyBentKneeFromPassingStraight) {
  const auto h = barelyBentRightKnee();
  const std::vector<HingeLimit> limits = measureHingeLimits(h.clip, h.mapping);
  Clip scaled = h.clip;
  RangeSettings range;
  range.scale_C = 2.0; // shins: 0.5..4.5 degrees scaled about their mean to -1.5..6.5
  applyRange(scaled, h.mapping, h.segmentation, range);
  limitHinges(scaled, limits);
  const int thigh = h.mapping.joint(Role::rightUpperLeg);
  const int shin = h.mapping.joint(Role::rightLowerLeg);
  const int foot = h.mapping.joint(Role::rightFoot);
  for (int k = 0; k < scaled.frameCount(); ++k) {
    // Flexion about the anatomical axis, +X, measured here from the positions alone.
    const std::vector<Transform> model = modelPose(scaled, k);
    const float flexion =
        glm::degrees(hingeFlexion(model[thigh].translation, model[shin].translation,
                                  model[foot].translation, glm::vec3(1.0F, 0.0F, 0.0F)));
    EXPECT_GE(flexion, -1e-3F) << "frame " << k;
  }
}

TEST(HingeLimits, RangeTwoKeepsANearlyStraightKneeAndElbowWithinFiveDegreesOfStraight) {
  const auto h = nearlyStraightHinges();
  std::vector<HingeLimit> limits = measureHingeLimits(h.clip, h.mapping);
  std::erase_if(limits, [](const HingeLimit& limit) { // the two that never swing
    return limit.role == Role::rightLowerLeg || limit.role == Role::leftLowerArm;
  });
  Clip scaled = h.clip;
  RangeSettings range;
  range.scale_A = 2.0; // forearms
  range.scale_C = 2.0; // shins
  applyRange(scaled, h.mapping, h.segmentation, range);
  // Without the limit both hinges swing more than 5 degrees past straight.
  for (const std::vector<float>& hinge : flexions(scaled, limits)) {
    EXPECT_LT(*std::min_element(hinge.begin(), hinge.end()), -5.0F);
  }
  Clip limited = scaled;
  limitHinges(limited, limits);
  EXPECT_FALSE(limited.validate().has_value());
  const auto before = flexions(scaled, limits);
  const auto after = flexions(limited, limits);
  for (size_t i = 0; i < limits.size(); ++i) {
    for (size_t k = 0; k < after[i].size(); ++k) {
      EXPECT_GE(after[i][k], -1e-3F) << "hinge " << i << " frame " << k; // never past straight
      EXPECT_LE(after[i][k], 5.0F + std::max(0.0F, before[i][k]) + 1e-3F);
      if (before[i][k] >= 5.0F) { // the source-like part of the swing is left alone
        EXPECT_NEAR(after[i][k], before[i][k], 1e-3F);
      }
    }
  }
}

TEST(HingeLimits, TheChainNeverBendsAHingePastStraight) {
  const auto h = nearlyStraightHinges();
  EmotionProfile wide;
  wide.name = "wide";
  wide.range.scale_A = 2.0;
  wide.range.scale_C = 2.0;
  const Result<PreparedClip> input = prepareClip(h.clip, h.mapping, h.segmentation);
  ASSERT_TRUE(input.ok()) << input.error().message();
  const auto result = applyEmotion(*input, wide, {});
  ASSERT_TRUE(result.ok()) << result.error().message();
  const std::vector<HingeLimit> limits = measureHingeLimits(h.clip, h.mapping);
  for (const std::vector<float>& hinge : flexions(result->clip, limits)) {
    EXPECT_GE(*std::min_element(hinge.begin(), hinge.end()), -1e-3F);
  }
}

TEST(HingeLimits, LimitFlexionIsSmoothAndKeepsTheSourceRange) {
  const auto h = nearlyStraightHinges();
  const HingeLimit limit = measureHingeLimits(h.clip, h.mapping).front(); // 2..40 degrees
  float previous = limitFlexion(limit, glm::radians(-60.0F));
  EXPECT_GT(previous, 0.0F);
  for (float degrees = -60.0F; degrees <= 180.0F; degrees += 0.25F) {
    const float x = glm::radians(degrees);
    const float y = limitFlexion(limit, x);
    EXPECT_GE(y, limit.axis.min_flexion_rad);
    EXPECT_LE(y, limit.axis.max_flexion_rad);
    EXPECT_GE(y, previous); // monotone, and never steeper than the input (slope <= 1)
    EXPECT_LE(y - previous, glm::radians(0.25F) + 1e-5F);
    if (degrees >= 2.0F && degrees <= 145.0F) {
      EXPECT_FLOAT_EQ(y, x);
    }
    previous = y;
  }
}

} // namespace
} // namespace emotionize
