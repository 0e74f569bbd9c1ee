#include "segment/signal_filter.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {

std::vector<glm::vec3> gaussianSmooth(std::span<const glm::vec3> signal, double sigma_frames) {
  std::vector<glm::vec3> out(signal.begin(), signal.end());
  if (!(sigma_frames > 0.0) || signal.size() < 2) {
    return out;
  }
  // Readers bound the frame rate, so sigma stays small; the cap keeps the int conversion and
  // the kernel's size defined whatever a caller passes.
  constexpr double kMaxRadius = 1 << 20;
  const int radius = static_cast<int>(std::min(std::ceil(3.0 * sigma_frames), kMaxRadius));
  std::vector<double> kernel(static_cast<size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    const double w = std::exp(-0.5 * (i * i) / (sigma_frames * sigma_frames));
    kernel[static_cast<size_t>(i + radius)] = w;
    sum += w;
  }
  const int last = static_cast<int>(signal.size()) - 1;
  const std::vector<glm::dvec3> wide(signal.begin(), signal.end());
  for (int k = 0; k <= last; ++k) {
    glm::dvec3 acc{0.0};
    if (k - radius >= 0 && k + radius <= last) {
      // Inside, no tap needs clamping: the same sum in the same order, without the clamps.
      const glm::dvec3* window = wide.data() + (k - radius);
      for (size_t i = 0; i < kernel.size(); ++i) {
        acc += kernel[i] * window[i];
      }
    } else {
      for (int i = -radius; i <= radius; ++i) {
        acc += kernel[static_cast<size_t>(i + radius)] * wide[std::clamp(k + i, 0, last)];
      }
    }
    out[k] = glm::vec3(acc / sum);
  }
  return out;
}

std::vector<glm::vec3> velocities(std::span<const glm::vec3> signal, double fps) {
  const int n = static_cast<int>(signal.size());
  std::vector<glm::vec3> out(signal.size(), glm::vec3(0.0F));
  if (n < 2) {
    return out;
  }
  const auto rate = static_cast<float>(fps);
  out[0] = (signal[1] - signal[0]) * rate;
  out[n - 1] = (signal[n - 1] - signal[n - 2]) * rate;
  for (int k = 1; k + 1 < n; ++k) {
    out[k] = (signal[k + 1] - signal[k - 1]) * (0.5F * rate);
  }
  return out;
}

std::vector<float> magnitudes(std::span<const glm::vec3> vectors) {
  std::vector<float> out;
  out.reserve(vectors.size());
  for (const glm::vec3& v : vectors) {
    out.push_back(glm::length(v));
  }
  return out;
}

} // namespace emotionize
