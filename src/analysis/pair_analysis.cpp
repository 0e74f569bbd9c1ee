#include "analysis/pair_analysis.hpp"

#include <cmath>
#include <limits>

namespace emotionize {

Result<PairAnalysis> analyzePairs(const std::vector<PathPair>& paths, const EmotionProfile& base) {
  PairAnalysis analysis;
  std::vector<EmotionProfile> profiles;
  for (const auto& [neutralPath, emotionalPath] : paths) {
    Result<Take> neutral = loadTake(neutralPath, std::nullopt);
    if (!neutral) {
      return neutral.error();
    }
    Result<Take> emotional = loadTake(emotionalPath, neutral->measures.segmentation.main_effector);
    if (!emotional) {
      return emotional.error();
    }
    TakePair pair{
        neutralPath.stem().string(), std::move(neutral.value()), std::move(emotional.value()), {}};
    pair.real = measureStyleChange(pair.neutral.measures, pair.emotional.measures);
    Result<CalibrationResult> fit = calibrateProfile(pair.neutral, pair.real, base);
    if (!fit) {
      return Error{neutralPath.string(), fit.error().message()};
    }
    profiles.push_back(fit->profile);
    analysis.fits.push_back(std::move(fit.value()));
    analysis.pairs.push_back(std::move(pair));
  }
  analysis.combined = medianProfile(profiles, base);
  return analysis;
}

Result<JointFitResult> fitPairsJointly(const PairAnalysis& analysis,
                                       const JointFitOptions& options) {
  std::vector<FitPair> pairs;
  for (const TakePair& pair : analysis.pairs) {
    const PreparedClip& n = pair.neutral.prepared;
    const PreparedClip& e = pair.emotional.prepared;
    const FeatureVector neutral = describeMotion(n.clip(), n.mapping());
    pairs.push_back(
        {&pair.neutral, neutral,
         scaleChange(perceptualChange(neutral, describeMotion(e.clip(), e.mapping())))});
  }
  return fitJointly(pairs, analysis.combined, fitParameters(), options);
}

Result<std::vector<HeldOut>> leaveOneOut(const PairAnalysis& analysis, const EmotionProfile& base) {
  if (analysis.pairs.size() < 2) {
    return Error{"", "leave-one-out needs at least two pairs"};
  }
  std::vector<HeldOut> out;
  for (size_t held = 0; held < analysis.pairs.size(); ++held) {
    std::vector<EmotionProfile> others;
    for (size_t i = 0; i < analysis.fits.size(); ++i) {
      if (i != held) {
        others.push_back(analysis.fits[i].profile);
      }
    }
    const TakePair& pair = analysis.pairs[held];
    Result<StyleChange> reproduced = styleChangeOf(pair.neutral, medianProfile(others, base));
    if (!reproduced) {
      return reproduced.error();
    }
    out.push_back({pair.label, pair.real, reproduced.value()});
  }
  return out;
}

double reproducedShare(const StyleQuantity& quantity, const StyleChange& real,
                       const StyleChange& reproduced) {
  const double r = quantity.get(real);
  const double o = quantity.get(reproduced);
  if (quantity.is_ratio) {
    if (std::abs(std::log(r)) < std::log(1.03)) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return std::log(o) / std::log(r);
  }
  if (std::abs(r) < 1.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return o / r;
}

} // namespace emotionize
