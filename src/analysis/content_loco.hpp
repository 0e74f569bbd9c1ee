#pragma once
// The calibration set as the judge sees it, and leave-one-content-out.
//
// A calibration set is a list of (emotion, neutral take, emotional take) triples; the neutral
// take's file stem names the content (the action), so the pairs of one content share their
// neutral file. Each pair is loaded once (analysis/pair_analysis.hpp's TakePair), measured
// (analysis/perceptual_change.hpp) and calibrated on its own (analysis/calibration.hpp), the
// per-pair fit that the median method combines and the joint fit starts from.
//
// Leave-one-content-out, for each content: the judge's centroids come from the real changes of
// the other contents (analysis/judge.hpp), each emotion's profile is calibrated on its pairs of
// the other contents (the median of their per-pair fits, or that refined by the joint fit,
// analysis/joint_fit.hpp), applied to the left-out neutral take, and the change it makes is
// judged: 4-way label, 3-way label, strength towards the emotion.

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/calibration.hpp"
#include "analysis/joint_fit.hpp"
#include "analysis/judge.hpp"
#include "analysis/pair_analysis.hpp"

namespace emotionize {

struct CalibrationEntry {
  std::string emotion;
  std::filesystem::path neutral;
  std::filesystem::path emotional;
};

struct CalibrationPair {
  std::string emotion;
  std::string content; // the neutral take's stem
  TakePair takes;
  FeatureVector neutral_features{};
  FeatureVector real_change{}; // unscaled, neutral -> emotional
  CalibrationResult single_fit;
};

// Loads, measures and calibrates every entry. Errors name the file.
[[nodiscard]] Result<std::vector<CalibrationPair>>
loadCalibrationSet(const std::vector<CalibrationEntry>& entries);

// The judge over the scaled real changes of the pairs whose content is not `leftOut` (every
// pair for an empty `leftOut`).
[[nodiscard]] Judge judgeOf(const std::vector<CalibrationPair>& set, const std::string& leftOut);

enum class FitMethod { median, joint };

// One emotion's profile from the pairs of that emotion whose content is not `leftOut`.
[[nodiscard]] Result<EmotionProfile> fitEmotion(const std::vector<CalibrationPair>& set,
                                                const std::string& emotion,
                                                const std::string& leftOut, FitMethod method,
                                                const EmotionProfile& base,
                                                const JointFitOptions& options = {});

struct JudgedVariant {
  std::string content;
  std::string emotion;
  FeatureVector generated{}; // scaled, neutral -> variant
  std::string label_4way;
  std::string label_3way;
  double strength = 0.0;
  double acted_strength = 0.0; // the actor's own take, by the same judge
};

[[nodiscard]] Result<std::vector<JudgedVariant>>
leaveOneContentOut(const std::vector<CalibrationPair>& set, FitMethod method,
                   const JointFitOptions& options = {});

// Judges given profiles (one per emotion, by name) on every pair's neutral take, with the
// judge of the whole set: how the shipped profiles stand on the data they were fitted on.
[[nodiscard]] Result<std::vector<JudgedVariant>>
judgeProfiles(const std::vector<CalibrationPair>& set, const std::vector<EmotionProfile>& profiles);

struct JudgeSummary {
  int variants = 0;
  int correct_4way = 0;
  int other_emotion_3way = 0; // labelled as a different emotion among the three
  double mean_strength = 0.0;
  std::vector<std::pair<std::string, double>> emotion_strength; // mean per emotion
};
[[nodiscard]] JudgeSummary summarize(const std::vector<JudgedVariant>& variants);

// Markdown: one row per variant, then the summary.
[[nodiscard]] std::string judgeTable(const std::vector<JudgedVariant>& variants);

} // namespace emotionize
