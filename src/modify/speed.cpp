#include "modify/speed.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/pose.hpp"
#include "segment/effector_signals.hpp"

namespace emotionize {
namespace {

constexpr double kMinRelativeSpeed = 0.1;
constexpr double kMaxRelativeSpeed = 10.0;

// The main end effector's body-space speed per frame (central differences), or empty when it
// is not mapped.
std::vector<double> effectorSpeed(const Clip& clip, const HumanoidMapping& mapping,
                                  const Segmentation& segmentation) {
  const int effector = mapping.joint(segmentation.main_effector);
  if (effector < 0 || effector >= clip.jointCount() || clip.frameCount() < 2) {
    return {};
  }
  const std::vector<glm::vec3> path = bodyTrack(clip, mapping, effector);
  const int last = clip.frameCount() - 1;
  std::vector<double> speed(path.size());
  for (int k = 0; k <= last; ++k) {
    const int a = std::max(k - 1, 0);
    const int b = std::min(k + 1, last);
    speed[k] = glm::distance(path[b], path[a]) * clip.fps / (b - a);
  }
  return speed;
}

// Output time (seconds from the start) of every source frame.
std::vector<double> outputTimes(const Clip& clip, const Segmentation& segmentation,
                                const SpeedSettings& settings, const std::vector<double>& speed) {
  const double sharpness = std::max(settings.acceleration_sharpness, -1.0);
  std::vector<double> time(static_cast<size_t>(clip.frameCount()), 0.0);
  std::vector<double> weight;
  for (const Period& period : segmentation.periods) {
    const int frames = period.end_frame - period.start_frame;
    if (frames <= 0) {
      continue;
    }
    const double duration =
        frames / clip.fps / (settings.tempo_factor * settings.factorFor(period.category));
    weight.assign(static_cast<size_t>(frames + 1), 1.0);
    if (sharpness != 0.0 && !speed.empty()) {
      double mean = 0.0;
      for (int k = period.start_frame; k <= period.end_frame; ++k) {
        mean += speed[k];
      }
      mean /= frames + 1;
      if (mean > 1e-9) {
        for (int i = 0; i <= frames; ++i) {
          const double relative = std::clamp(speed[period.start_frame + i] / mean,
                                             kMinRelativeSpeed, kMaxRelativeSpeed);
          weight[i] = std::pow(relative, -sharpness);
        }
      }
    }
    double total = 0.0;
    for (int i = 0; i < frames; ++i) {
      total += weight[i] + weight[i + 1];
    }
    double elapsed = 0.0;
    for (int i = 0; i < frames; ++i) {
      elapsed += (weight[i] + weight[i + 1]) / total * duration;
      time[period.start_frame + i + 1] = time[period.start_frame] + elapsed;
    }
  }
  return time;
}

} // namespace

TimeWarp buildTimeWarp(const Clip& clip, const HumanoidMapping& mapping,
                       const Segmentation& segmentation, const SpeedSettings& settings,
                       double output_fps) {
  assert(checkTiling(segmentation, clip.frameCount()).ok() && output_fps > 0.0);
  TimeWarp warp;
  warp.output_fps = output_fps;
  const int last = clip.frameCount() - 1;
  if (last < 1) {
    warp.source_frame.assign(static_cast<size_t>(std::max(clip.frameCount(), 0)), 0.0);
    return warp;
  }
  const bool shaped = settings.acceleration_sharpness != 0.0;
  std::vector<double> time =
      outputTimes(clip, segmentation, settings,
                  shaped ? effectorSpeed(clip, mapping, segmentation) : std::vector<double>{});
  const auto outputFrames = static_cast<int>(std::lround(time.back() * output_fps)) + 1;
  // Stretch to a whole number of output frames so the last one shows the last source frame.
  const double stretch = (outputFrames - 1) / output_fps / time.back();
  for (double& t : time) {
    t *= stretch;
  }
  warp.source_frame.resize(static_cast<size_t>(outputFrames));
  for (int i = 0; i < outputFrames; ++i) {
    const double t = i / output_fps;
    const auto upper = std::upper_bound(time.begin(), time.end(), t);
    const int k = std::clamp(static_cast<int>(upper - time.begin()) - 1, 0, last - 1);
    const double span = time[k + 1] - time[k];
    double source = span > 0.0 ? k + std::clamp((t - time[k]) / span, 0.0, 1.0) : k;
    // Land exactly on source samples where the warp passes through them.
    if (std::abs(source - std::round(source)) < 1e-9) {
      source = std::round(source);
    }
    warp.source_frame[i] = source;
  }
  warp.source_frame.front() = 0.0;
  warp.source_frame.back() = last;
  return warp;
}

Clip resampleClip(const Clip& clip, const TimeWarp& warp) {
  Clip out;
  out.name = clip.name;
  out.skeleton = clip.skeleton;
  out.fps = warp.output_fps;
  out.start_time_s = clip.start_time_s;
  const auto joints = static_cast<size_t>(clip.jointCount());
  out.frames.resize(warp.source_frame.size() * joints);
  for (size_t i = 0; i < warp.source_frame.size(); ++i) {
    sampleLocalPose(clip, warp.source_frame[i],
                    std::span<Transform>(out.frames).subspan(i * joints, joints));
  }
  out.makeHemisphereContinuous();
  return out;
}

double outputFrameOf(const TimeWarp& warp, double source_frame) {
  const std::vector<double>& s = warp.source_frame;
  if (s.size() < 2 || source_frame <= s.front()) {
    return 0.0;
  }
  if (source_frame >= s.back()) {
    return static_cast<double>(s.size() - 1);
  }
  const auto upper = std::upper_bound(s.begin(), s.end(), source_frame);
  const auto i = static_cast<size_t>(upper - s.begin()) - 1;
  const double span = s[i + 1] - s[i];
  return static_cast<double>(i) + (span > 0.0 ? (source_frame - s[i]) / span : 0.0);
}

Segmentation warpSegmentation(const Segmentation& segmentation, const TimeWarp& warp) {
  Segmentation out = segmentation;
  const auto map = [&](int frame) {
    return static_cast<int>(std::lround(outputFrameOf(warp, frame)));
  };
  for (Period& period : out.periods) {
    period.start_frame = map(period.start_frame);
    period.end_frame = map(period.end_frame);
  }
  for (FootContact& contact : out.contacts) {
    contact.start_frame = map(contact.start_frame);
    contact.end_frame = map(contact.end_frame);
  }
  return out;
}

} // namespace emotionize
