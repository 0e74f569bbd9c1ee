#include "modify/constraints.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <string>

#include "core/pose.hpp"
#include "modify/effector_targets.hpp"
#include "modify/foot_drift.hpp"
#include "modify/foot_lock.hpp"
#include "modify/warped_source.hpp"

namespace emotionize {
namespace {

// Why the pass cannot use this warp, or nothing. An unusable warp of the right length for an
// unwarped clip is replaced by the identity.
std::optional<std::string> checkWarp(const Clip& output, const Clip& source, TimeWarp& warp) {
  if (warp.outputFrameCount() != output.frameCount()) {
    if (output.frameCount() != source.frameCount()) {
      return "the time warp has " + std::to_string(warp.outputFrameCount()) +
             " frames but the output clip " + std::to_string(output.frameCount());
    }
    warp.output_fps = output.fps;
    warp.source_frame.resize(static_cast<size_t>(output.frameCount()));
    for (int k = 0; k < output.frameCount(); ++k) {
      warp.source_frame[k] = k;
    }
  }
  const double last = source.frameCount() - 1;
  for (size_t k = 0; k < warp.source_frame.size(); ++k) {
    const double f = warp.source_frame[k];
    if (!(f >= -1e-6 && f <= last + 1e-6) || (k > 0 && f < warp.source_frame[k - 1])) {
      return "time warp frame " + std::to_string(k) + " shows source frame " + std::to_string(f) +
             ": expected a non-decreasing source frame in 0.." + std::to_string(last);
    }
  }
  return std::nullopt;
}

// Horizontal path length of a joint over a whole clip, metres.
double horizontalPath(const Clip& clip, int joint, const glm::vec3& up) {
  const std::vector<glm::vec3> track = jointTrack(clip, joint, 0, clip.frameCount() - 1);
  double length = 0.0;
  for (size_t k = 1; k < track.size(); ++k) {
    const glm::vec3 step = track[k] - track[k - 1];
    length += glm::length(step - glm::dot(step, up) * up);
  }
  return length;
}

// `output` is `source` bit for bit, shown frame for frame by `warp`.
bool showsSourceUnchanged(const Clip& output, const Clip& source, const TimeWarp& warp) {
  if (output.frames.size() != source.frames.size() || output.fps != source.fps) {
    return false;
  }
  for (size_t k = 0; k < warp.source_frame.size(); ++k) {
    if (warp.source_frame[k] != static_cast<double>(k)) {
      return false;
    }
  }
  const auto same = [](const Transform& a, const Transform& b) {
    return a.translation == b.translation && a.rotation == b.rotation && a.scale == b.scale;
  };
  return std::equal(output.frames.begin(), output.frames.end(), source.frames.begin(), same);
}

// The legs and the hips of the output before the pass (with their ancestors): all the report
// compares the held clip with, at a fraction of a whole clip's copy.
struct LegsBefore {
  JointSubset joints;
  Clip clip; // joint joints.column(j) is joint j of the output

  LegsBefore(const Clip& output, const std::vector<LegChain>& legs, int hips)
      : joints(output.skeleton, legJoints(legs, hips)), clip(extractJoints(output, joints)) {}

  [[nodiscard]] std::vector<glm::vec3> track(int joint, int first, int last) const {
    return jointTrack(clip, joints.column(joint), first, last);
  }
  [[nodiscard]] const Transform& local(int frame, int joint) const {
    return clip.local(frame, joints.column(joint));
  }

private:
  static std::vector<int> legJoints(const std::vector<LegChain>& legs, int hips) {
    std::vector<int> joints{hips};
    for (const LegChain& leg : legs) {
      joints.insert(joints.end(), {leg.chain.upper, leg.chain.lower, leg.chain.end});
    }
    return joints;
  }
};

struct ContactSummary {
  HeldContact held;
  std::array<double, 3> drift_m{}; // source, before, after
};

ContactSummary summarizeContact(const LockedContact& locked, const LegChain& leg,
                                const LegsBefore& before, const Clip& after,
                                const WarpedSource& warped, const HumanoidMapping& mapping,
                                int blendFrames) {
  ContactSummary summary;
  std::array<double, 3>& drifts = summary.drift_m;
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  const int foot = leg.chain.end;
  const OutputInterval& out = locked.output;
  // The source as the output shows it (same instants), so a faster variant that skips the
  // last half frame of a contact is compared like for like.
  std::vector<glm::vec3> sourceTrack;
  for (int k = out.first; k <= out.last; ++k) {
    sourceTrack.push_back(warped.model(k, foot).translation);
  }
  drifts[0] = horizontalDrift(sourceTrack, up);
  drifts[1] = horizontalDrift(before.track(foot, out.first, out.last), up);
  const std::vector<glm::vec3> held = jointTrack(after, foot, out.first, out.last);
  drifts[2] = horizontalDrift(held, up);

  float targetError = 0.0F;
  for (int k = out.first; k <= out.last; ++k) {
    targetError = std::max(targetError, glm::length(held[k - out.first] - locked.footprint_shift -
                                                    warped.model(k, foot).translation));
  }
  float correction = 0.0F;
  float pelvisDrop = 0.0F;
  const int hips = mapping.joint(Role::hips);
  std::vector<glm::vec3> hipsBefore;
  std::vector<glm::vec3> hipsAfter;
  if (hips >= 0) {
    hipsBefore = before.track(hips, out.first, out.last);
    hipsAfter = jointTrack(after, hips, out.first, out.last);
  }
  for (int k = std::max(0, out.first - blendFrames);
       k <= std::min(after.frameCount() - 1, out.last + blendFrames); ++k) {
    for (const int joint : {leg.chain.upper, leg.chain.lower}) {
      correction = std::max(correction, angleBetween(before.local(k, joint).rotation,
                                                     after.local(k, joint).rotation));
    }
    if (hips >= 0 && k >= out.first && k <= out.last) {
      const size_t i = static_cast<size_t>(k - out.first);
      const float drop = glm::dot(hipsBefore[i] - hipsAfter[i], up);
      pelvisDrop = std::max(pelvisDrop, drop);
    }
  }

  HeldContact& contact = summary.held;
  contact.output_first = out.first;
  contact.output_last = out.last;
  contact.drift = {100.0 * drifts[0], 100.0 * drifts[1], 100.0 * drifts[2]};
  contact.max_target_error_mm = 1000.0 * targetError;
  contact.max_correction_deg = glm::degrees(correction);
  contact.pelvis_lowered_cm = 100.0 * pelvisDrop;
  return summary;
}

} // namespace

ConstraintResult applyConstraints(Clip& output, const Clip& source, const TimeWarp& warp,
                                  const HumanoidMapping& mapping, const Segmentation& segmentation,
                                  const std::vector<EffectorTarget>& targets,
                                  const StrideShift& stride) {
  ConstraintResult result;
  TimeWarp usedWarp = warp;
  std::optional<std::string> problem;
  if (output.skeleton.names != source.skeleton.names ||
      output.skeleton.parents != source.skeleton.parents) {
    problem = "the output clip's skeleton differs from the source's";
  } else if (source.frameCount() == 0 || output.frameCount() == 0) {
    problem = "the clip has no frames";
  } else {
    problem = checkWarp(output, source, usedWarp);
  }
  if (problem) {
    result.skipped = std::move(problem);
    return result;
  }
  assert(!output.validate()); // hemisphere-continuous, as the holds need

  const int blendFrames =
      std::max(1, static_cast<int>(std::lround(kConstraintBlendSeconds * output.fps)));
  const std::vector<LegChain> legs =
      legChains(mapping, output.skeleton, measureHingeLimits(source, mapping));
  const LegsBefore before(output, legs, mapping.joint(Role::hips));
  // The joints the pass reads from the warped source: the legs, and targets' effectors.
  std::vector<int> sourceJoints = warpedSourceJoints(legs);
  for (const EffectorTarget& target : targets) {
    sourceJoints.push_back(mapping.joint(target.effector));
  }
  const WarpedSource warped(source, usedWarp, sourceJoints);
  std::vector<LockedContact> locked = planContacts(segmentation, legs, source, usedWarp);
  for (LockedContact& contact : locked) {
    contact.footprint_shift = footprintShift(stride, contact.contact, segmentation.loops);
  }
  const glm::vec3 loopShift = stride.per_frame.empty() ? glm::vec3(0.0F) : stride.per_frame.back();
  // The source itself, frame for frame (the neutral profile): every planted foot already is
  // where the source has it, so holding it could only add the IK's rounding and bend the legs
  // the source holds straight. The report then measures the unchanged clip.
  if (!showsSourceUnchanged(output, source, usedWarp)) {
    lockFeet(output, source, warped, mapping, legs, locked, blendFrames, segmentation.loops,
             loopShift);
  }
  result.blend_frames = blendFrames;
  result.effector_targets =
      holdEffectorTargets(output, source, usedWarp, warped, mapping, targets, blendFrames, stride);

  std::array<double, 3> sums{};
  int held = 0;
  for (const LockedContact& contact : locked) {
    ContactOutcome& outcome = result.contacts.emplace_back();
    outcome.side = contact.contact.side;
    outcome.source_first = contact.contact.start_frame;
    outcome.source_last = contact.contact.end_frame;
    if (contact.leg < 0) {
      outcome.not_held = contact.not_held;
      continue;
    }
    ++held;
    ContactSummary summary =
        summarizeContact(contact, legs[contact.leg], before, output, warped, mapping, blendFrames);
    for (size_t i = 0; i < sums.size(); ++i) {
      sums[i] += summary.drift_m[i];
    }
    outcome.side = legs[contact.leg].side;
    outcome.held = summary.held;
  }
  const double count = std::max<double>(1.0, static_cast<double>(held));
  result.contact_count = held;
  result.mean_drift = {100.0 * sums[0] / count, 100.0 * sums[1] / count, 100.0 * sums[2] / count};
  const int hips = mapping.joint(Role::hips);
  if (hips >= 0 && hips < output.jointCount()) {
    const glm::vec3 up = verticalAxis(mapping.frame.up);
    result.hips_path =
        HipsPathM{horizontalPath(source, hips, up), horizontalPath(output, hips, up)};
  }
  return result;
}

} // namespace emotionize
