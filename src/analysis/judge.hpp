#pragma once
// The judge: a nearest-centroid classifier over scaled perceptual changes
// (analysis/perceptual_change.hpp). Each emotion's centroid is the mean of its scaled real
// changes (neutral -> acted take of the same action); neutral is a centroid at the origin. A
// change is labelled by the nearest centroid (Euclidean, in scaled units) among all of them
// ("4-way" with three emotions) and among the emotions alone ("3-way": which emotion it looks
// most like, even when it is weak). Its strength towards an emotion is its projection on that
// emotion's centroid divided by the centroid's squared length: 1 = as strong as the mean acted
// change, 0 = none of it, negative = the opposite way.

#include <string>
#include <vector>

#include "analysis/perceptual_change.hpp"

namespace emotionize {

struct Centroid {
  std::string emotion;
  FeatureVector scaled{};
};

struct LabelledChange {
  std::string emotion;
  FeatureVector scaled{};
};

struct Judge {
  std::vector<Centroid> centroids; // emotions only, in first-seen order

  // The mean scaled change per emotion.
  [[nodiscard]] static Judge fromChanges(const std::vector<LabelledChange>& changes);

  // "neutral" or an emotion's name.
  [[nodiscard]] std::string label(const FeatureVector& scaled, bool withNeutral) const;
  // NaN for an emotion the judge has no centroid for (or a zero centroid).
  [[nodiscard]] double strength(const FeatureVector& scaled, const std::string& emotion) const;
};

} // namespace emotionize
