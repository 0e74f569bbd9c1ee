#pragma once
// Calibration that keeps the size of the change: one emotion's parameters fitted jointly over
// all its pairs, minimising the scaled perceptual distance (analysis/perceptual_change.hpp)
// between the change the profile makes on each neutral take and the actor's real change.
//
// Loss: the sum over pairs of a Huber function of the pair's distance d (d^2 / 2 up to
// `huber_delta` scaled units, linear beyond), so one odd pair pulls with a bounded force
// instead of the square of its error. Minimised by Levenberg-Marquardt over the coordinates of
// analysis/fit_parameters.hpp (forward-difference Jacobian, bounds by clamping, Huber by
// reweighting each pair every iteration). Parameters outside the table keep their value in
// `start`. Each evaluation runs the emotion chain (no constraints, as analysis/calibration.hpp)
// on every pair's neutral take, so a fit costs about iterations x (parameters + 2) x pairs
// chain runs.
//
// Action classes: the fit knows none. Give it the pairs of one class and the parameter rows of
// that class's profile section, and it fits that class.

#include <vector>

#include "analysis/fit_parameters.hpp"
#include "analysis/perceptual_change.hpp"
#include "analysis/take.hpp"
#include "core/result.hpp"
#include "emotion/profile.hpp"

namespace emotionize {

struct FitPair {
  const Take* neutral = nullptr;    // outlives the fit
  FeatureVector neutral_features{}; // describeMotion of the neutral take
  FeatureVector real_scaled{};      // scaleChange of the real change
};

struct JointFitOptions {
  int max_iterations = 8;
  double huber_delta = 1.5;      // scaled units of one pair's distance
  double difference_step = 0.1;  // in fit coordinates
  double min_improvement = 1e-3; // relative: stop when the loss falls by less
};

struct JointFitResult {
  EmotionProfile profile;
  double start_loss = 0.0;
  double loss = 0.0;
  std::vector<double> pair_distance; // scaled, at the result, per pair
  int iterations = 0;
  int evaluations = 0; // chain runs
};

// The scaled change `profile` makes on the pair's neutral take.
[[nodiscard]] Result<FeatureVector> generatedChange(const FitPair& pair,
                                                    const EmotionProfile& profile);

// Needs at least one pair.
[[nodiscard]] Result<JointFitResult> fitJointly(const std::vector<FitPair>& pairs,
                                                const EmotionProfile& start,
                                                const std::vector<FitParameter>& parameters,
                                                const JointFitOptions& options = {});

} // namespace emotionize
