#include "quality/motion_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modify/foot_drift.hpp"
#include "modify/hold_window.hpp"
#include "modify/warped_source.hpp"
#include "quality/hinge.hpp"
#include "quality/limits.hpp"
#include "quality/model_frames.hpp"
#include "quality/peaks.hpp"

namespace emotionize {
namespace {

constexpr Role kFloorRoles[] = {Role::leftFoot, Role::leftToes, Role::rightFoot, Role::rightToes};

// The warp as given, or the identity for an empty one (same frame counts).
TimeWarp usableWarp(const TimeWarp& warp, const Clip& source, const Clip& output) {
  if (warp.outputFrameCount() == output.frameCount() ||
      output.frameCount() != source.frameCount()) {
    return warp;
  }
  TimeWarp identity;
  identity.output_fps = output.fps;
  for (int k = 0; k < output.frameCount(); ++k) {
    identity.source_frame.push_back(k);
  }
  return identity;
}

// Every joint the checks read: the mapped roles' joints.
std::vector<int> mappedJoints(const HumanoidMapping& mapping) {
  std::vector<int> joints;
  for (const RoleAssignment& role : mapping.roles) {
    joints.push_back(role.joint);
  }
  return joints;
}

std::vector<JointMotion> measureJoints(const Clip& source, const Clip& output,
                                       const HumanoidMapping& mapping) {
  std::vector<JointMotion> joints;
  for (int r = 0; r < kRoleCount; ++r) {
    const int joint = mapping.roles[r].joint;
    if (joint < 0) {
      continue;
    }
    const AngularRates before = angularRates(source, joint);
    const AngularRates after = angularRates(output, joint);
    joints.push_back(
        {static_cast<Role>(r), comparePeaks(before.speed, after.speed, kAngularSpeedFloor_degps),
         comparePeaks(before.acceleration, after.acceleration, kAngularAccelerationFloor_degps2)});
  }
  return joints;
}

std::vector<glm::vec3> horizontalTrack(const ModelFrames& frames, int joint, const glm::vec3& up) {
  std::vector<glm::vec3> track;
  for (int k = 0; k < frames.frameCount(); ++k) {
    const glm::vec3 p = frames.position(k, joint);
    track.push_back(p - glm::dot(p, up) * up);
  }
  return track;
}

std::vector<HingeExtension> measureHinges(const std::vector<Hinge>& hinges,
                                          const ModelFrames& before, const ModelFrames& after,
                                          const Clip& output) {
  std::vector<HingeExtension> out;
  for (const Hinge& hinge : hinges) {
    HingeExtension e;
    e.role = hinge.role;
    e.source_min_deg = std::numeric_limits<double>::max();
    e.source_max_deg = std::numeric_limits<double>::lowest();
    for (int k = 0; k < before.frameCount(); ++k) {
      const double flexion = signedFlexionDeg(hinge, before, k);
      e.source_min_deg = std::min(e.source_min_deg, flexion);
      e.source_max_deg = std::max(e.source_max_deg, flexion);
    }
    e.output_min_deg = std::numeric_limits<double>::max();
    e.output_max_deg = std::numeric_limits<double>::lowest();
    for (int k = 0; k < after.frameCount(); ++k) {
      const double flexion = signedFlexionDeg(hinge, after, k);
      if (flexion < e.output_min_deg) {
        e.output_min_deg = flexion;
        e.output_min_time_s = output.timeOf(k);
      }
      e.output_max_deg = std::max(e.output_max_deg, flexion);
    }
    e.beyond_deg = std::max(0.0, std::min(0.0, e.source_min_deg) - e.output_min_deg);
    out.push_back(e);
  }
  return out;
}

// The largest turn of the hinge's direction over one analysis step, degrees per 1/30 s, and the
// frame where that step starts.
std::pair<double, int> largestTurn(const Hinge& hinge, const ModelFrames& frames, double fps) {
  const int step = analysisStep(fps);
  const double perStandardStep = (fps / step) / kAnalysisRate_hz;
  std::pair<double, int> largest{0.0, 0};
  for (int k = 0; k + step < frames.frameCount(); ++k) {
    const auto a = hingeDirection(hinge, frames, k);
    const auto b = hingeDirection(hinge, frames, k + step);
    if (!a || !b) {
      continue;
    }
    const double turn =
        glm::degrees(std::atan2(static_cast<double>(glm::length(glm::cross(*a, *b))),
                                static_cast<double>(glm::dot(*a, *b)))) *
        perStandardStep;
    if (turn > largest.first) {
      largest = {turn, k};
    }
  }
  return largest;
}

std::vector<KneeSwivel> measureKnees(const std::vector<Hinge>& hinges, const ModelFrames& before,
                                     const ModelFrames& after, const Clip& source,
                                     const Clip& output) {
  std::vector<KneeSwivel> knees;
  for (const Hinge& hinge : hinges) {
    if (hinge.role != Role::leftLowerLeg && hinge.role != Role::rightLowerLeg) {
      continue;
    }
    const auto [outputTurn, frame] = largestTurn(hinge, after, output.fps);
    knees.push_back({hinge.side, largestTurn(hinge, before, source.fps).first, outputTurn,
                     output.timeOf(frame)});
  }
  return knees;
}

FloorPenetration measurePenetration(const ModelFrames& before, const ModelFrames& after,
                                    const HumanoidMapping& mapping, const Clip& output,
                                    const glm::vec3& up) {
  FloorPenetration worst;
  for (const Role role : kFloorRoles) {
    const int joint = mapping.joint(role);
    if (joint < 0) {
      continue;
    }
    float floor = std::numeric_limits<float>::max();
    for (int k = 0; k < before.frameCount(); ++k) {
      floor = std::min(floor, glm::dot(before.position(k, joint), up));
    }
    for (int k = 0; k < after.frameCount(); ++k) {
      const double depth = floor - glm::dot(after.position(k, joint), up);
      if (depth > worst.depth_m) {
        worst = {depth, role, output.timeOf(k)};
      }
    }
  }
  return worst;
}

FootSlide measureSlide(const Clip& source, const TimeWarp& warp, const ModelFrames& after,
                       const HumanoidMapping& mapping, const Segmentation& segmentation,
                       const Clip& output, const glm::vec3& up) {
  FootSlide worst;
  const std::vector<int> feet = {mapping.joint(Role::leftFoot), mapping.joint(Role::rightFoot)};
  const WarpedSource warped(source, warp, feet);
  for (const FootContact& contact : segmentation.contacts) {
    const int foot = feet[contact.side == Side::left ? 0 : 1];
    if (foot < 0 || contact.end_frame >= source.frameCount()) {
      continue;
    }
    const OutputInterval interval = outputFramesOf(contact.start_frame, contact.end_frame, warp);
    if (interval.empty()) {
      continue;
    }
    std::vector<glm::vec3> shown;
    std::vector<glm::vec3> held;
    for (int k = interval.first; k <= interval.last; ++k) {
      shown.push_back(warped.model(k, foot).translation);
      held.push_back(after.position(k, foot));
    }
    const double sourceDrift = horizontalDrift(shown, up);
    const double outputDrift = horizontalDrift(held, up);
    if (worst.contacts == 0 || outputDrift - sourceDrift > worst.excess_m) {
      worst.side = contact.side;
      worst.source_start_frame = contact.start_frame;
      worst.output_start_s = output.timeOf(interval.first);
      worst.source_m = sourceDrift;
      worst.output_m = outputDrift;
      worst.excess_m = outputDrift - sourceDrift;
    }
    ++worst.contacts;
  }
  return worst;
}

WarpRate measureWarp(const TimeWarp& warp, const Clip& source, const Clip& output) {
  WarpRate out;
  const std::vector<double>& s = warp.source_frame;
  const double toSeconds = warp.output_fps / source.fps;
  double previous = 0.0;
  for (size_t k = 0; k + 1 < s.size(); ++k) {
    const double rate = (s[k + 1] - s[k]) * toSeconds;
    if (k == 0) {
      out.min_rate = out.max_rate = rate;
    } else {
      out.min_rate = std::min(out.min_rate, rate);
      out.max_rate = std::max(out.max_rate, rate);
      if (std::abs(rate - previous) > out.max_jump) {
        out.max_jump = std::abs(rate - previous);
        out.max_jump_time_s = output.timeOf(static_cast<int>(k));
      }
    }
    previous = rate;
  }
  return out;
}

} // namespace

MotionQuality measureMotionQuality(const Clip& source, const Clip& output, const TimeWarp& warp,
                                   const HumanoidMapping& mapping,
                                   const Segmentation& sourceSegmentation) {
  MotionQuality quality;
  const TimeWarp shown = usableWarp(warp, source, output);
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  const std::vector<int> joints = mappedJoints(mapping);
  const ModelFrames before(source, joints);
  const ModelFrames after(output, joints);

  quality.joints = measureJoints(source, output, mapping);
  if (const int hips = mapping.joint(Role::hips); hips >= 0) {
    quality.hips_horizontal_speed =
        comparePeaks(linearSpeed(source, horizontalTrack(before, hips, up)),
                     linearSpeed(output, horizontalTrack(after, hips, up)),
                     kHipsSpeedFloor * mapping.frame.height_m);
  }
  const std::vector<Hinge> hinges = sourceHinges(mapping, before);
  quality.hinges = measureHinges(hinges, before, after, output);
  quality.knees = measureKnees(hinges, before, after, source, output);
  quality.penetration = measurePenetration(before, after, mapping, output, up);
  if (shown.outputFrameCount() == output.frameCount()) {
    quality.slide = measureSlide(source, shown, after, mapping, sourceSegmentation, output, up);
    quality.warp = measureWarp(shown, source, output);
  }
  quality.source_seam = measureLoopSeam(source, mapping);
  quality.output_seam = measureLoopSeam(output, mapping);
  return quality;
}

} // namespace emotionize
