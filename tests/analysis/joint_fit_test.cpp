// The joint fit: on a change whose profile is known (the sample walk and its own emotionize
// output) it finds that profile again; one odd pair moves it less than it moves a least-squares
// fit; the parameter table reads and writes the schema's keys.

#include <cmath>

#include <gtest/gtest.h>

#include "analysis/fit_parameters.hpp"
#include "analysis/joint_fit.hpp"
#include "emotion/profile_schema.hpp"
#include "support/sample_take.hpp"

namespace emotionize {
namespace {

EmotionProfile knownProfile() {
  EmotionProfile p;
  p.speed.tempo_factor = 0.75;
  p.range.scale_B = 0.6;
  p.posture[PostureGroup::head].pitch_deg = 12.0;
  p.posture[PostureGroup::spine].pitch_deg = 5.0;
  return p;
}

FitPair pairOf(const Take& take, const FeatureVector& realScaled) {
  return {&take, describeMotion(take.prepared.clip(), take.prepared.mapping()), realScaled};
}

TEST(JointFit, RecoversTheProfileThatMadeAChange) {
  const Take walk = test::sampleWalkTake();
  FitPair pair = pairOf(walk, {});
  Result<FeatureVector> target = generatedChange(pair, knownProfile());
  ASSERT_TRUE(target.ok());
  pair.real_scaled = *target;
  Result<JointFitResult> fit = fitJointly({pair}, EmotionProfile{}, fitParameters());
  ASSERT_TRUE(fit.ok()) << fit.error().message();
  EXPECT_LT(fit->loss, 0.05 * fit->start_loss);
  EXPECT_LT(fit->pair_distance[0], 0.5); // scaled units: under half a viewer-visible step
  EXPECT_NEAR(fit->profile.speed.tempo_factor, 0.75, 0.75 * 0.1);
  EXPECT_NEAR(fit->profile.range.scale_B, 0.6, 0.6 * 0.15);
}

TEST(JointFit, OneOddPairPullsLessThanInALeastSquaresFit) {
  const Take walk = test::sampleWalkTake();
  FitPair pair = pairOf(walk, {});
  Result<FeatureVector> target = generatedChange(pair, knownProfile());
  ASSERT_TRUE(target.ok());
  pair.real_scaled = *target;
  FitPair odd = pair;
  odd.real_scaled[static_cast<size_t>(Feature::tempo)] += 8.0; // far faster than the others
  const std::vector<FitPair> pairs = {pair, pair, odd};
  JointFitOptions leastSquares;
  leastSquares.huber_delta = 1e6;
  Result<JointFitResult> robust = fitJointly(pairs, EmotionProfile{}, fitParameters());
  Result<JointFitResult> squared =
      fitJointly(pairs, EmotionProfile{}, fitParameters(), leastSquares);
  ASSERT_TRUE(robust.ok() && squared.ok());
  const double robustError = std::abs(std::log(robust->profile.speed.tempo_factor / 0.75));
  const double squaredError = std::abs(std::log(squared->profile.speed.tempo_factor / 0.75));
  EXPECT_LT(robustError, 0.6 * squaredError);
}

TEST(FitParameters, EveryRowIsANumberKeyOfTheSchemaWithinItsRange) {
  for (const FitParameter& parameter : fitParameters()) {
    EmotionProfile profile;
    const double inside = 0.5 * (parameter.min + parameter.max);
    parameter.set(profile, inside);
    EXPECT_DOUBLE_EQ(parameterValue(parameter, profile), inside) << parameter.path;
    EXPECT_NEAR(fromCoordinate(parameter, toCoordinate(parameter, inside)), inside, 1e-12);
    EXPECT_DOUBLE_EQ(fromCoordinate(parameter, 1e3), parameter.max) << parameter.path;
  }
  EXPECT_DOUBLE_EQ(parameterValue(fitParameters().front(), EmotionProfile{}), 1.0); // tempo
}

} // namespace
} // namespace emotionize
