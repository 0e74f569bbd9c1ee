#include "emotion/measure.hpp"

#include <cmath>

#include "core/pose.hpp"
#include "emotion/body_frame.hpp"
#include "segment/effector_signals.hpp"

namespace emotionize {
namespace {

// Largest angle between two rotations of `joint` in frames [start, end], by a double sweep:
// the frame furthest from the first, then the frame furthest from that one.
double angularExtent(const Clip& clip, int joint, int start, int end) {
  const auto furthestFrom = [&](const glm::quat& from, float& angle) {
    int best = start;
    angle = 0.0F;
    for (int k = start; k <= end; ++k) {
      const float a = angleBetween(from, clip.local(k, joint).rotation);
      if (a > angle) {
        angle = a;
        best = k;
      }
    }
    return best;
  };
  float angle = 0.0F;
  const int a = furthestFrom(clip.local(start, joint).rotation, angle);
  furthestFrom(clip.local(a, joint).rotation, angle);
  return glm::degrees(static_cast<double>(angle));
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
      sum[category] += angularExtent(clip, joint, period.start_frame, period.end_frame);
      ++count[category];
    }
  }
  for (size_t c = 0; c < 3; ++c) {
    out.range_extent_deg[c] = count[c] > 0 ? sum[c] / count[c] : 0.0;
  }
}

// Pitch and roll (degrees) of a direction in the character frame.
glm::dvec2 tilt(const glm::vec3& direction, const FrameAxes& axes) {
  const double up = glm::dot(direction, axes.up);
  return {glm::degrees(std::atan2(glm::dot(direction, axes.forward), up)),
          glm::degrees(std::atan2(glm::dot(direction, axes.right), up))};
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

// In the head's local space: the direction the head points along (towards its first child,
// else continuing the bone from its parent in the rest pose).
glm::vec3 headAxisLocal(const Clip& clip, int head) {
  for (const int child : clip.skeleton.children(head)) {
    const glm::vec3 offset = clip.skeleton.rest[child].translation;
    if (glm::length(offset) > 1e-6F) {
      return offset;
    }
  }
  std::vector<Transform> rest;
  localToModel(clip.skeleton, clip.skeleton.rest, rest);
  const int parent = clip.skeleton.parents[head];
  const glm::vec3 bone =
      parent >= 0 ? rest[head].translation - rest[parent].translation : glm::vec3(0, 1, 0);
  return glm::inverse(rest[head].rotation) * bone;
}

void measurePosture(const Clip& clip, const HumanoidMapping& mapping, ClipMeasurements& out) {
  const int head = mapping.joint(Role::head);
  const int neck = mapping.has(Role::neck) ? mapping.joint(Role::neck) : head;
  const int spineTop = topSpineJoint(mapping);
  if (head < 0 || clip.frameCount() == 0) {
    return;
  }
  const std::vector<FrameAxes> axes = characterAxesOverTime(clip, mapping);
  const glm::vec3 headAxis = headAxisLocal(clip, head);
  glm::dvec2 headSum(0.0);
  glm::dvec2 spineSum(0.0);
  std::vector<Transform> model;
  for (int k = 0; k < clip.frameCount(); ++k) {
    localToModel(clip.skeleton, framePose(clip, k), model);
    headSum += tilt(model[head].rotation * headAxis, axes[k]);
    if (spineTop >= 0 && spineTop != neck) {
      spineSum += tilt(model[neck].translation - model[spineTop].translation, axes[k]);
    }
  }
  const double n = clip.frameCount();
  out.head_pitch_deg = headSum.x / n;
  out.head_roll_deg = headSum.y / n;
  out.spine_pitch_deg = spineSum.x / n;
  out.spine_roll_deg = spineSum.y / n;
}

void measureMotion(const Clip& clip, const HumanoidMapping& mapping, const Segmentation& seg,
                   ClipMeasurements& out) {
  const ModelTracks tracks = computeModelTracks(clip);
  const int effector = mapping.joint(seg.main_effector);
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
    double sum = 0.0;
    for (const Period& period : seg.periods) {
      double low = INFINITY;
      double high = -INFINITY;
      for (int k = period.start_frame; k <= period.end_frame; ++k) {
        const double height = glm::dot(tracks.at(k, hips), mapping.frame.up);
        low = std::min(low, height);
        high = std::max(high, height);
      }
      sum += high - low;
    }
    out.bounce_extent_m = sum / static_cast<double>(seg.periods.size());
  }
}

double rounded(double value) {
  return std::round(value * 1e4) / 1e4;
}

nlohmann::ordered_json ratio(double before, double after, const char* unit) {
  nlohmann::ordered_json out;
  out[std::string("before_") + unit] = rounded(before);
  out[std::string("after_") + unit] = rounded(after);
  out["ratio"] = before > 1e-9 ? nlohmann::ordered_json(rounded(after / before)) : nullptr;
  return out;
}

nlohmann::ordered_json difference(double before, double after) {
  return {
      {"before", rounded(before)}, {"after", rounded(after)}, {"change", rounded(after - before)}};
}

} // namespace

ClipMeasurements measureClip(const Clip& clip, const HumanoidMapping& mapping,
                             const Segmentation& segmentation) {
  ClipMeasurements out;
  out.duration_s = clip.duration();
  measureRange(clip, mapping, segmentation, out);
  measurePosture(clip, mapping, out);
  measureMotion(clip, mapping, segmentation, out);
  return out;
}

nlohmann::ordered_json compareMeasurements(const ClipMeasurements& before,
                                           const ClipMeasurements& after) {
  nlohmann::ordered_json tempo = ratio(before.duration_s, after.duration_s, "s");
  tempo["effector_speed"] = ratio(before.effector_speed_mps, after.effector_speed_mps, "mps");
  nlohmann::ordered_json range;
  for (const RangeCategory c : {RangeCategory::A, RangeCategory::B, RangeCategory::C}) {
    const auto i = static_cast<size_t>(c);
    range[std::string(categoryName(c))] =
        ratio(before.range_extent_deg[i], after.range_extent_deg[i], "deg");
  }
  range["bounce"] = ratio(before.bounce_extent_m, after.bounce_extent_m, "m");
  nlohmann::ordered_json posture;
  posture["head_pitch_deg"] = difference(before.head_pitch_deg, after.head_pitch_deg);
  posture["head_roll_deg"] = difference(before.head_roll_deg, after.head_roll_deg);
  posture["spine_pitch_deg"] = difference(before.spine_pitch_deg, after.spine_pitch_deg);
  posture["spine_roll_deg"] = difference(before.spine_roll_deg, after.spine_roll_deg);
  return {{"tempo", tempo}, {"range", range}, {"posture", posture}};
}

} // namespace emotionize
