#include "emotion/measure.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/pose.hpp"
#include "emotion/amplitude.hpp"
#include "emotion/body_frame.hpp"
#include "segment/effector_signals.hpp"

namespace emotionize {
namespace {

// Joint `joint`'s local rotations over frames start..end.
std::vector<glm::quat> rotationTrack(const Clip& clip, int joint, int start, int end) {
  std::vector<glm::quat> track;
  track.reserve(static_cast<size_t>(end - start + 1));
  for (int k = start; k <= end; ++k) {
    track.push_back(clip.local(k, joint).rotation); // hemisphere-continuous
  }
  return track;
}

void measureRange(const Clip& clip, const HumanoidMapping& mapping, const Segmentation& seg,
                  ClipMeasurements& out) {
  std::array<double, 3> sum{};
  std::array<int, 3> count{};
  for (const RoleInfo& info : roleTable()) {
    const int joint = mapping.joint(info.role);
    if (joint < 0) {
      continue;
    }
    const auto category = static_cast<size_t>(info.category);
    for (const Period& period : seg.periods) {
      sum[category] +=
          rotationAmplitudeDeg(rotationTrack(clip, joint, period.start_frame, period.end_frame));
      ++count[category];
    }
  }
  for (size_t c = 0; c < 3; ++c) {
    out.range_amplitude_deg[c] = count[c] > 0 ? sum[c] / count[c] : 0.0;
  }
}

// The top of the mapped spine chain (upperChest, chest, spine, else hips), or -1.
int topSpineJoint(const HumanoidMapping& mapping) {
  for (const Role role : {Role::upperChest, Role::chest, Role::spine, Role::hips}) {
    if (mapping.has(role)) {
      return mapping.joint(role);
    }
  }
  return -1;
}

// Per period, the middle of the range the angle covers; averaged over periods. Unlike a mean
// over frames this does not move when a time warp lingers in one part of a period.
double periodMidrange(const std::vector<double>& angle, const Segmentation& seg) {
  if (seg.periods.empty()) {
    return 0.0;
  }
  double sum = 0.0;
  for (const Period& period : seg.periods) {
    const auto first = angle.begin() + period.start_frame;
    const auto [low, high] = std::minmax_element(first, angle.begin() + period.end_frame + 1);
    sum += 0.5 * (*low + *high);
  }
  return sum / static_cast<double>(seg.periods.size());
}

void measurePosture(const Clip& clip, const HumanoidMapping& mapping, const Segmentation& seg,
                    ClipMeasurements& out) {
  const int head = mapping.joint(Role::head);
  const int neck = mapping.has(Role::neck) ? mapping.joint(Role::neck) : head;
  const int spineTop = topSpineJoint(mapping);
  if (head < 0 || clip.frameCount() == 0) {
    return;
  }
  const std::vector<FrameAxes> axes = characterAxesOverTime(clip, mapping);
  const glm::vec3 headAxis = headAxisLocal(clip, head);
  const auto frames = static_cast<size_t>(clip.frameCount());
  std::vector<double> headPitch(frames, 0.0);
  std::vector<double> headRoll(frames, 0.0);
  std::vector<double> spinePitch(frames, 0.0);
  std::vector<double> spineRoll(frames, 0.0);
  const std::vector<int> read = {head, neck, spineTop};
  const JointSubset subset(clip.skeleton, read);
  std::vector<Transform> model;
  for (int k = 0; k < clip.frameCount(); ++k) {
    localToModel(clip.skeleton, framePose(clip, k), subset, model);
    const glm::dvec2 h = tiltDeg(model[head].rotation * headAxis, axes[k]);
    headPitch[k] = h.x;
    headRoll[k] = h.y;
    if (spineTop >= 0 && spineTop != neck) {
      const glm::dvec2 s = tiltDeg(model[neck].translation - model[spineTop].translation, axes[k]);
      spinePitch[k] = s.x;
      spineRoll[k] = s.y;
    }
  }
  out.head_pitch_deg = periodMidrange(headPitch, seg);
  out.head_roll_deg = periodMidrange(headRoll, seg);
  out.spine_pitch_deg = periodMidrange(spinePitch, seg);
  out.spine_roll_deg = periodMidrange(spineRoll, seg);
}

void measureMotion(const Clip& clip, const HumanoidMapping& mapping, const Segmentation& seg,
                   ClipMeasurements& out) {
  const int effector = mapping.joint(seg.main_effector);
  const ModelTracks tracks = computeModelTracks(clip, bodyTrackJoints(mapping, effector));
  if (effector >= 0 && out.duration_s > 0.0) {
    const std::vector<glm::vec3> path = bodyTrack(tracks, mapping, effector);
    double length = 0.0;
    for (size_t k = 1; k < path.size(); ++k) {
      length += glm::distance(path[k], path[k - 1]);
    }
    out.effector_speed_mps = length / out.duration_s;
  }
  const int hips = mapping.joint(Role::hips);
  if (hips >= 0 && !seg.periods.empty()) {
    // Height along the clip's up (+Y), not the leaning body's.
    std::vector<double> height(static_cast<size_t>(clip.frameCount()));
    for (int k = 0; k < clip.frameCount(); ++k) {
      height[k] = tracks.at(k, hips).y;
    }
    double sum = 0.0;
    for (const Period& period : seg.periods) {
      sum += scalarAmplitude(std::span<const double>(height).subspan(
          period.start_frame, period.end_frame - period.start_frame + 1));
    }
    out.bounce_amplitude_m = sum / static_cast<double>(seg.periods.size());
  }
}

} // namespace

ClipMeasurements measureClip(const Clip& clip, const HumanoidMapping& mapping,
                             const Segmentation& segmentation) {
  assert(periodsWithin(segmentation, clip.frameCount()));
  ClipMeasurements out;
  out.duration_s = clip.duration();
  measureRange(clip, mapping, segmentation, out);
  measurePosture(clip, mapping, segmentation, out);
  measureMotion(clip, mapping, segmentation, out);
  return out;
}

} // namespace emotionize
