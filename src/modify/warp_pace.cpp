#include "modify/warp_pace.hpp"

#include <algorithm>
#include <cmath>

#include "modify/period_pivot.hpp"
#include "segment/effector_signals.hpp"
#include "segment/signal_filter.hpp"

namespace emotionize {
namespace {

constexpr double kSmoothingSeconds = 0.1;
constexpr double kDurationTolerance = 1e-12; // relative
constexpr int kMaxSolveSteps = 1000;

// The main end effector's body-space speed (metres per second) at every frame, smoothed; across
// the seam for a loop. Empty when the effector is not mapped.
std::vector<double> effectorSpeed(const Clip& clip, const HumanoidMapping& mapping,
                                  const Segmentation& segmentation, bool loop) {
  const int effector = mapping.joint(segmentation.main_effector);
  if (effector < 0 || effector >= clip.jointCount()) {
    return {};
  }
  std::vector<glm::vec3> path = bodyTrack(clip, mapping, effector);
  const int frames = static_cast<int>(path.size());
  const double sigma = kSmoothingSeconds * clip.fps;
  // A loop's last frame is its first: the path continues with frames 1, 2, ... after it.
  const int pad = loop ? std::min(frames - 2, static_cast<int>(std::ceil(3.0 * sigma)) + 1) : 0;
  std::vector<glm::vec3> padded;
  padded.reserve(path.size() + 2 * static_cast<size_t>(pad));
  padded.insert(padded.end(), path.end() - 1 - pad, path.end() - 1);
  padded.insert(padded.end(), path.begin(), path.end());
  padded.insert(padded.end(), path.begin() + 1, path.begin() + 1 + pad);
  const std::vector<float> speed = magnitudes(velocities(gaussianSmooth(padded, sigma), clip.fps));
  return {speed.begin() + pad, speed.begin() + pad + frames};
}

// Keeps the log-rate's steps between neighbouring frames within what kMaxRateChange and
// kMaxRateStep allow (warp_pace.hpp): the rate r = exp(log_rate) / fps (source seconds per output
// second) changes by exp(2 log_rate) / (fps x output_fps) x (its log step per source frame) per
// output frame. Only lowers values (the lower envelope of slopes), so a step is taken by slowing
// down before the faster side rather than by rushing the slower one: where the effector turns
// round at a period boundary, the body is not hurried for longer. One pass each way: afterwards
// every frame lies within the allowed rise of both neighbours.
void limitLogRateSteps(std::vector<double>& log_rate, double fps, double output_fps) {
  const double perFrame = std::min(kMaxRateChange / output_fps, kMaxRateStep);
  const auto rise = [&](double from) {
    const double step = perFrame * fps * output_fps / std::exp(2.0 * from);
    // The rise u ends where the rate is higher: u e^(2u) <= step holds for u = step / (1 + 2 step)
    // (as 2u <= ln(1 + 2 step)), which grows with step.
    return step / (1.0 + 2.0 * step);
  };
  for (size_t k = 1; k < log_rate.size(); ++k) {
    log_rate[k] = std::min(log_rate[k], log_rate[k - 1] + rise(log_rate[k - 1]));
  }
  for (size_t k = log_rate.size() - 1; k-- > 0;) {
    log_rate[k] = std::min(log_rate[k], log_rate[k + 1] + rise(log_rate[k + 1]));
  }
}

double blended(const PivotBlend& b, const std::vector<double>& perPeriod) {
  return perPeriod[b.period_a] +
         static_cast<double>(b.weight) * (perPeriod[b.period_b] - perPeriod[b.period_a]);
}

// The shaping's log-rate at every frame: sharpness · ln(clamped v / v_mean); zeros without an
// effector or sharpness.
std::vector<double> shapingLogRate(const Clip& clip, const HumanoidMapping& mapping,
                                   const Segmentation& segmentation, const SpeedSettings& settings,
                                   const std::vector<PivotBlend>& blend, bool loop) {
  const auto frames = static_cast<size_t>(clip.frameCount());
  std::vector<double> shaping(frames, 0.0);
  const double sharpness = std::clamp(settings.acceleration_sharpness, -1.0, 1.0);
  if (sharpness == 0.0) {
    return shaping;
  }
  const std::vector<double> speed = effectorSpeed(clip, mapping, segmentation, loop);
  if (speed.empty()) {
    return shaping;
  }
  std::vector<double> mean;
  for (const Period& period : segmentation.periods) {
    double sum = 0.0;
    for (int k = period.start_frame; k <= period.end_frame; ++k) {
      sum += speed[k];
    }
    mean.push_back(sum / (period.end_frame - period.start_frame + 1));
  }
  // ln(v / v_mean) saturated smoothly (tanh) at ±ln(kRateLimit): a hard clamp would turn a
  // speed that swings far beyond the limit into a square wave, whose edges jump the rate.
  const double limit = std::log(kRateLimit);
  for (size_t k = 0; k < frames; ++k) {
    const double reference = blended(blend[k], mean);
    if (reference > 1e-9) {
      const double relative = std::max(speed[k] / reference, 1e-6);
      shaping[k] = sharpness * limit * std::tanh(std::log(relative) / limit);
    }
  }
  return shaping;
}

} // namespace

std::vector<double> warpPace(const Clip& clip, const HumanoidMapping& mapping,
                             const Segmentation& segmentation, const SpeedSettings& settings,
                             double output_fps) {
  const std::vector<Period>& periods = segmentation.periods;
  const int frames = clip.frameCount();
  const bool loop = segmentation.loops && frames > 1;
  const std::vector<PivotBlend> blend = periodPivotBlend(
      periods, frames, loop, std::vector<double>(periods.size(), 0.0), kRateFadeShare);
  const std::vector<double> shaping =
      shapingLogRate(clip, mapping, segmentation, settings, blend, loop);

  // Per period: the asked duration (seconds) and the log of its mean rate (source frames per
  // second); and the offset from it that the shaping needs to keep the duration, solved below.
  std::vector<double> asked;
  std::vector<double> meanLogRate;
  for (const Period& period : periods) {
    const double sourceFrames = period.end_frame - period.start_frame;
    asked.push_back(sourceFrames / clip.fps /
                    (settings.tempo_factor * settings.factorFor(period.category)));
    meanLogRate.push_back(std::log(std::max(sourceFrames, 1.0) / std::max(asked.back(), 1e-300)));
  }
  std::vector<double> offset(periods.size(), 0.0);
  const double limit = std::log(kRateLimit);
  std::vector<double> pace(static_cast<size_t>(frames));
  std::vector<double> logRate(static_cast<size_t>(frames));
  const auto update = [&] {
    for (int k = 0; k < frames; ++k) {
      const double departure = limit * std::tanh((blended(blend[k], offset) + shaping[k]) / limit);
      logRate[k] = blended(blend[k], meanLogRate) + departure;
    }
    limitLogRateSteps(logRate, clip.fps, output_fps);
    for (int k = 0; k < frames; ++k) {
      pace[k] = std::exp(-logRate[k]);
    }
  };
  // A period's duration falls with its own offset over the middle half of it, which dominates;
  // the fades couple neighbours weakly. The saturation only slows the step down (its slope is
  // at most 1), so the fixed point converges monotonically.
  update();
  for (int step = 0; step < kMaxSolveSteps; ++step) {
    double worst = 0.0;
    for (size_t p = 0; p < periods.size(); ++p) {
      if (periods[p].end_frame == periods[p].start_frame) {
        continue;
      }
      double duration = 0.0;
      for (int k = periods[p].start_frame; k < periods[p].end_frame; ++k) {
        duration += 0.5 * (pace[k] + pace[k + 1]);
      }
      const double error = std::log(duration / asked[p]);
      offset[p] += error;
      worst = std::max(worst, std::abs(error));
    }
    update();
    if (worst < kDurationTolerance) {
      break;
    }
  }
  return pace;
}

} // namespace emotionize
