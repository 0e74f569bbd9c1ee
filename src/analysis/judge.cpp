#include "analysis/judge.hpp"

#include <limits>

namespace emotionize {

Judge Judge::fromChanges(const std::vector<LabelledChange>& changes) {
  Judge judge;
  std::vector<int> counts;
  for (const LabelledChange& change : changes) {
    size_t i = 0;
    while (i < judge.centroids.size() && judge.centroids[i].emotion != change.emotion) {
      ++i;
    }
    if (i == judge.centroids.size()) {
      judge.centroids.push_back({change.emotion, {}});
      counts.push_back(0);
    }
    for (size_t f = 0; f < change.scaled.size(); ++f) {
      judge.centroids[i].scaled[f] += change.scaled[f];
    }
    ++counts[i];
  }
  for (size_t i = 0; i < judge.centroids.size(); ++i) {
    for (double& v : judge.centroids[i].scaled) {
      v /= counts[i];
    }
  }
  return judge;
}

std::string Judge::label(const FeatureVector& scaled, bool withNeutral) const {
  std::string best = "neutral";
  double bestDistance = withNeutral ? squaredLength(scaled) : std::numeric_limits<double>::max();
  for (const Centroid& c : centroids) {
    FeatureVector difference{};
    for (size_t f = 0; f < scaled.size(); ++f) {
      difference[f] = scaled[f] - c.scaled[f];
    }
    if (const double d = squaredLength(difference); d < bestDistance) {
      bestDistance = d;
      best = c.emotion;
    }
  }
  return best;
}

double Judge::strength(const FeatureVector& scaled, const std::string& emotion) const {
  for (const Centroid& c : centroids) {
    const double length = squaredLength(c.scaled);
    if (c.emotion == emotion && length > 0.0) {
      return dot(scaled, c.scaled) / length;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

} // namespace emotionize
