#include "modify/speed.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/pose.hpp"
#include "modify/warp_pace.hpp"

namespace emotionize {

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
  std::vector<double> pace = warpPace(clip, mapping, segmentation, settings, output_fps);
  // Output time at every source frame: the integral of the pace, linear between frames.
  std::vector<double> time(pace.size(), 0.0);
  for (int k = 0; k < last; ++k) {
    time[k + 1] = time[k] + 0.5 * (pace[k] + pace[k + 1]);
  }
  const auto outputFrames = static_cast<int>(std::lround(time.back() * output_fps)) + 1;
  // Stretch to a whole number of output frames so the last one shows the last source frame;
  // pace in output frames from here on.
  const double scale = (outputFrames - 1) / time.back();
  for (int k = 0; k <= last; ++k) {
    time[k] *= scale;
    pace[k] *= scale;
  }
  warp.source_frame.resize(static_cast<size_t>(outputFrames));
  int k = 0;
  for (int i = 0; i < outputFrames; ++i) {
    const double t = i;
    while (k < last - 1 && time[k + 1] <= t) {
      ++k;
    }
    // Inside [k, k + 1] the output time is time[k] + pace[k] u + (pace[k + 1] - pace[k]) u² / 2;
    // u solves it for t (the stable root of the quadratic).
    const double elapsed = std::max(t - time[k], 0.0);
    const double half = 0.5 * (pace[k + 1] - pace[k]);
    const double root = std::sqrt(std::max(pace[k] * pace[k] + 4.0 * half * elapsed, 0.0));
    const double u = elapsed > 0.0 ? std::clamp(2.0 * elapsed / (pace[k] + root), 0.0, 1.0) : 0.0;
    double source = k + u;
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
