#include "quality/peaks.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {
namespace {

// The rotation taking unit quaternion a to b, in the parent's frame, as axis times angle
// (radians); the short way round.
glm::dvec3 rotationVector(const glm::quat& a, const glm::quat& b) {
  glm::dquat r = glm::dquat(b) * glm::conjugate(glm::dquat(a));
  if (r.w < 0.0) {
    r = -r;
  }
  const glm::dvec3 axis(r.x, r.y, r.z);
  const double sine = glm::length(axis);
  if (sine < 1e-12) {
    return 2.0 * axis; // the small-angle limit
  }
  return axis * (2.0 * std::atan2(sine, r.w) / sine);
}

} // namespace

int analysisStep(double fps) {
  return std::max(1, static_cast<int>(std::lround(fps / kAnalysisRate_hz)));
}

AngularRates angularRates(const Clip& clip, int joint) {
  AngularRates rates;
  const int step = analysisStep(clip.fps);
  const double stepSeconds = step / clip.fps;
  std::vector<glm::dvec3> velocity;
  for (int k = 0; k + step < clip.frameCount(); ++k) {
    velocity.push_back(
        rotationVector(clip.local(k, joint).rotation, clip.local(k + step, joint).rotation) /
        stepSeconds);
    rates.speed.value.push_back(glm::degrees(glm::length(velocity.back())));
    rates.speed.time_s.push_back(clip.timeOf(k) + 0.5 * stepSeconds);
  }
  for (size_t i = 0; i + step < velocity.size(); ++i) {
    rates.acceleration.value.push_back(glm::degrees(glm::length(velocity[i + step] - velocity[i])) /
                                       stepSeconds);
    rates.acceleration.time_s.push_back(clip.timeOf(static_cast<int>(i) + step));
  }
  return rates;
}

RateSeries linearSpeed(const Clip& clip, std::span<const glm::vec3> positions) {
  RateSeries speed;
  const int step = analysisStep(clip.fps);
  const double stepSeconds = step / clip.fps;
  for (size_t k = 0; k + step < positions.size(); ++k) {
    speed.value.push_back(glm::distance(positions[k], positions[k + step]) / stepSeconds);
    speed.time_s.push_back(clip.timeOf(static_cast<int>(k)) + 0.5 * stepSeconds);
  }
  return speed;
}

PeakComparison comparePeaks(const RateSeries& source, const RateSeries& output, double floor) {
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (const double x : v) {
      sum += x;
    }
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  PeakComparison out;
  if (!source.value.empty()) {
    out.source_peak = *std::max_element(source.value.begin(), source.value.end());
  }
  if (!output.value.empty()) {
    const auto peak = std::max_element(output.value.begin(), output.value.end());
    out.output_peak = *peak;
    out.output_peak_time_s = output.time_s[peak - output.value.begin()];
  }
  out.source_mean = mean(source.value);
  out.output_mean = mean(output.value);
  const double speedUp = out.source_mean > 0.0 ? out.output_mean / out.source_mean : 0.0;
  out.relative_peak = out.output_peak / std::max(out.source_peak * speedUp, floor);
  return out;
}

} // namespace emotionize
