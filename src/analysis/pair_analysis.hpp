#pragma once
// Analysis of paired takes: for each (neutral, emotional) pair of the same action, the style
// change between them and a profile calibrated to reproduce it on the neutral take; the
// profiles of all pairs combined by their median, so one odd pair cannot drag the result.
// Leave-one-out checks how well that generalizes: each pair's neutral take is converted with
// the profile combined from the other pairs, and the change it gets is compared with the real
// one.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "analysis/calibration.hpp"
#include "analysis/joint_fit.hpp"
#include "analysis/style_change.hpp"
#include "analysis/take.hpp"

namespace emotionize {

struct TakePair {
  std::string label; // the neutral take's file stem
  Take neutral;
  Take emotional;   // segmented on the neutral take's main end effector
  StyleChange real; // neutral -> emotional
};

struct PairAnalysis {
  std::vector<TakePair> pairs;
  std::vector<CalibrationResult> fits; // one per pair, same order
  EmotionProfile combined;             // medianProfile of the fits
};

using PathPair = std::pair<std::filesystem::path, std::filesystem::path>; // neutral, emotional

// `base` supplies name, description and source, and the parameters that are not fitted.
[[nodiscard]] Result<PairAnalysis> analyzePairs(const std::vector<PathPair>& paths,
                                                const EmotionProfile& base);

// The median profile refined by the joint fit over every pair (analysis/joint_fit.hpp, the
// rows of analysis/fit_parameters.hpp), towards each pair's real perceptual change.
[[nodiscard]] Result<JointFitResult> fitPairsJointly(const PairAnalysis& analysis,
                                                     const JointFitOptions& options = {});

struct HeldOut {
  std::string label;
  StyleChange real;
  StyleChange reproduced; // neutral -> neutral converted with the other pairs' profile
};

// Needs at least two pairs.
[[nodiscard]] Result<std::vector<HeldOut>> leaveOneOut(const PairAnalysis& analysis,
                                                       const EmotionProfile& base);

// How much of a real change an output reproduces: for ratios the share of the log ratio, for
// angles the share of the difference (1 = all of it, 0 = none, negative = the wrong way).
// NaN when the real change is too small to share (ratio within 3% of 1, angle below 1°).
[[nodiscard]] double reproducedShare(const StyleQuantity& quantity, const StyleChange& real,
                                     const StyleChange& reproduced);

} // namespace emotionize
