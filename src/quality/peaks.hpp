#pragma once
// Rates of change over the quality measurement's analysis step (1/30 s, motion_quality.hpp),
// their peak and mean, and the comparison of an output's peak with its source's after the
// output's own overall speed-up is divided out.

#include <span>
#include <vector>

#include "core/clip.hpp"
#include "quality/motion_quality.hpp"

namespace emotionize {

inline constexpr double kAnalysisRate_hz = 30.0;

// Frames per analysis step at `fps`: round(fps / 30), at least 1 (1 below 45 fps).
[[nodiscard]] int analysisStep(double fps);

// Samples of a rate over a clip: value[i] at time_s[i] (the output's time base).
struct RateSeries {
  std::vector<double> value;
  std::vector<double> time_s;
};

// Angular speed (degrees per second) and acceleration (degrees per second squared) of one
// joint's local rotation, over windows of analysisStep(clip.fps) frames: speed sample i spans
// frames i..i+step, acceleration sample i frames i..i+2 step.
struct AngularRates {
  RateSeries speed;
  RateSeries acceleration;
};
[[nodiscard]] AngularRates angularRates(const Clip& clip, int joint);

// Speed (units per second) of a sampled position track (one position per frame at `clip`'s
// frames), over analysis-step windows.
[[nodiscard]] RateSeries linearSpeed(const Clip& clip, std::span<const glm::vec3> positions);

// Peak and mean of `output` against `source`: relative_peak = output_peak /
// max(source_peak * output_mean / source_mean, floor) (speed-up 0 when the source's mean is 0).
[[nodiscard]] PeakComparison comparePeaks(const RateSeries& source, const RateSeries& output,
                                          double floor);

} // namespace emotionize
