// Gaussian smoothing: edge-clamped, and the unclamped inner loop sums exactly like the edges do.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "segment/signal_filter.hpp"

namespace emotionize {
namespace {

// The definition, tap by tap with a clamped index everywhere.
std::vector<glm::vec3> smoothByDefinition(const std::vector<glm::vec3>& signal, double sigma) {
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  const int last = static_cast<int>(signal.size()) - 1;
  double sum = 0.0;
  std::vector<double> kernel;
  for (int i = -radius; i <= radius; ++i) {
    kernel.push_back(std::exp(-0.5 * (i * i) / (sigma * sigma)));
    sum += kernel.back();
  }
  std::vector<glm::vec3> out;
  for (int k = 0; k <= last; ++k) {
    glm::dvec3 acc{0.0};
    for (int i = -radius; i <= radius; ++i) {
      acc += kernel[static_cast<size_t>(i + radius)] *
             glm::dvec3(signal[static_cast<size_t>(std::clamp(k + i, 0, last))]);
    }
    out.push_back(glm::vec3(acc / sum));
  }
  return out;
}

std::vector<glm::vec3> wiggle(int n) {
  std::vector<glm::vec3> signal;
  for (int k = 0; k < n; ++k) {
    const auto t = static_cast<float>(k);
    signal.emplace_back(std::sin(0.3F * t), std::cos(1.7F * t) * 2.0F, 0.01F * t * t);
  }
  return signal;
}

TEST(SignalFilter, SmoothingEqualsTheClampedDefinitionBitForBit) {
  for (const int n : {1, 3, 10, 200}) {
    for (const double sigma : {0.7, 2.5, 6.0}) {
      const std::vector<glm::vec3> signal = wiggle(n);
      EXPECT_EQ(gaussianSmooth(signal, sigma), smoothByDefinition(signal, sigma))
          << n << " samples, sigma " << sigma;
    }
  }
}

TEST(SignalFilter, SmoothingFlattensANoisySignalAndKeepsAConstantOne) {
  const std::vector<glm::vec3> signal = wiggle(200);
  const std::vector<glm::vec3> smooth = gaussianSmooth(signal, 3.0);
  EXPECT_LT(std::abs(smooth[100].y), 0.5F * std::abs(signal[100].y) + 0.05F);
  const std::vector<glm::vec3> flat(50, glm::vec3(1.0F, -2.0F, 3.0F));
  for (const glm::vec3& p : gaussianSmooth(flat, 3.0)) {
    EXPECT_NEAR(p.x, 1.0F, 1e-6F);
    EXPECT_NEAR(p.y, -2.0F, 1e-6F);
  }
}

} // namespace
} // namespace emotionize
