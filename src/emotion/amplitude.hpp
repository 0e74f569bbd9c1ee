#pragma once
// The range measure's amplitude of one track over one period (emotion/measure.hpp): the mean
// distance of the samples from their mean, both weighted by the path each sample covers (half
// the step to each neighbour), so a time warp that lingers in one part of the period changes
// neither. Shared by the measure and the range modifier, which scales to hit it.

#include <span>
#include <vector>

#include "core/transform.hpp"

namespace emotionize {

template <typename T> struct PathWeighted {
  T mean;                     // the first sample when the track does not move
  std::vector<double> weight; // per sample: half the path to each neighbour
  double total = 0.0;         // sum of the weights
};

// The path-weighted mean of a non-empty track (hemisphere-continuous for rotations; the
// normalized weighted sum of the quaternions).
[[nodiscard]] PathWeighted<glm::quat> pathWeightedMean(std::span<const glm::quat> track);
[[nodiscard]] PathWeighted<double> pathWeightedMean(std::span<const double> values);

// Degrees. `track` is hemisphere-continuous (neighbours in the same hemisphere).
[[nodiscard]] double rotationAmplitudeDeg(std::span<const glm::quat> track);

// In the values' unit.
[[nodiscard]] double scalarAmplitude(std::span<const double> values);

// The same for points (Euclidean distances), e.g. rotation vectors in the tangent space at a
// period's mean, where it is a first-order picture of rotationAmplitudeDeg (in radians).
[[nodiscard]] double pointAmplitude(std::span<const glm::dvec3> points);

} // namespace emotionize
