#include "emotion/amplitude.hpp"

#include <cmath>
#include <vector>

namespace emotionize {
namespace {

// Weights of the samples by the path they cover (half the step on each side, steps[i] from
// sample i to the next).
std::vector<double> pathWeights(const std::vector<double>& steps) {
  std::vector<double> weight(steps.size() + 1, 0.0);
  for (size_t i = 0; i < steps.size(); ++i) {
    weight[i] += 0.5 * steps[i];
    weight[i + 1] += 0.5 * steps[i];
  }
  return weight;
}

} // namespace

PathWeighted<glm::quat> pathWeightedMean(std::span<const glm::quat> track) {
  std::vector<double> steps;
  steps.reserve(track.size() - 1);
  for (size_t k = 0; k + 1 < track.size(); ++k) {
    steps.push_back(angleBetween(track[k], track[k + 1]));
  }
  PathWeighted<glm::quat> out{track.front(), pathWeights(steps), 0.0};
  glm::dvec4 sum(0.0);
  for (size_t k = 0; k < track.size(); ++k) {
    const glm::quat& q = track[k];
    sum += out.weight[k] * glm::dvec4(q.x, q.y, q.z, q.w);
    out.total += out.weight[k];
  }
  if (out.total >= 1e-9) {
    sum = glm::normalize(sum);
    out.mean = glm::quat(static_cast<float>(sum.w), static_cast<float>(sum.x),
                         static_cast<float>(sum.y), static_cast<float>(sum.z));
  }
  return out;
}

double rotationAmplitudeDeg(std::span<const glm::quat> track) {
  if (track.empty()) {
    return 0.0;
  }
  const PathWeighted<glm::quat> mean = pathWeightedMean(track);
  if (mean.total < 1e-9) {
    return 0.0;
  }
  double amplitude = 0.0;
  for (size_t k = 0; k < track.size(); ++k) {
    amplitude += mean.weight[k] * angleBetween(track[k], mean.mean);
  }
  return glm::degrees(amplitude / mean.total);
}

PathWeighted<double> pathWeightedMean(std::span<const double> values) {
  std::vector<double> steps;
  steps.reserve(values.size() - 1);
  for (size_t k = 0; k + 1 < values.size(); ++k) {
    steps.push_back(std::abs(values[k + 1] - values[k]));
  }
  PathWeighted<double> out{0.0, pathWeights(steps), 0.0};
  for (size_t k = 0; k < values.size(); ++k) {
    out.mean += out.weight[k] * values[k];
    out.total += out.weight[k];
  }
  out.mean = out.total < 1e-12 ? values.front() : out.mean / out.total;
  return out;
}

double scalarAmplitude(std::span<const double> values) {
  if (values.empty()) {
    return 0.0;
  }
  const PathWeighted<double> mean = pathWeightedMean(values);
  if (mean.total < 1e-12) {
    return 0.0;
  }
  double amplitude = 0.0;
  for (size_t k = 0; k < values.size(); ++k) {
    amplitude += mean.weight[k] * std::abs(values[k] - mean.mean);
  }
  return amplitude / mean.total;
}

double pointAmplitude(std::span<const glm::dvec3> points) {
  // Weights as pathWeights gives them, from the steps on the fly: the range modifier's solver
  // calls this for every trial, so it allocates nothing.
  const size_t n = points.size();
  const auto step = [&](size_t k) { return glm::distance(points[k], points[k + 1]); };
  const auto forEachWeight = [&](auto visit) {
    double before = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const double after = k + 1 < n ? step(k) : 0.0;
      visit(k, 0.5 * (before + after));
      before = after;
    }
  };
  glm::dvec3 mean(0.0);
  double total = 0.0;
  forEachWeight([&](size_t k, double w) {
    mean += w * points[k];
    total += w;
  });
  if (total < 1e-12) {
    return 0.0;
  }
  mean /= total;
  double amplitude = 0.0;
  forEachWeight([&](size_t k, double w) { amplitude += w * glm::distance(points[k], mean); });
  return amplitude / total;
}

} // namespace emotionize
