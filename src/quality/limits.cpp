#include "quality/limits.hpp"

#include <string>

namespace emotionize {
namespace {

std::string sideFootName(Side side) {
  return side == Side::left ? "leftFoot" : "rightFoot";
}

std::string sideKneeName(Side side) {
  return side == Side::left ? "leftLowerLeg" : "rightLowerLeg";
}

} // namespace

const char* checkName(QualityCheck check) {
  switch (check) {
  case QualityCheck::angular_speed: return "angular_speed";
  case QualityCheck::angular_acceleration: return "angular_acceleration";
  case QualityCheck::hips_speed: return "hips_speed";
  case QualityCheck::hinge: return "hinge";
  case QualityCheck::knee_turn: return "knee_turn";
  case QualityCheck::penetration: return "penetration";
  case QualityCheck::slide: return "slide";
  case QualityCheck::rate_jump: return "rate_jump";
  case QualityCheck::loop_seam: return "loop_seam";
  }
  return "unknown";
}

std::vector<QualityBreach> qualityBreaches(const MotionQuality& q) {
  std::vector<QualityBreach> out;
  const auto add = [&](QualityCheck check, std::string joint, double time, double value,
                       double limit) {
    if (value > limit) {
      out.push_back({check, std::move(joint), time, value, limit});
    }
  };
  for (const JointMotion& j : q.joints) {
    add(QualityCheck::angular_speed, std::string(roleName(j.role)), j.speed.output_peak_time_s,
        j.speed.relative_peak, kMaxRelativeAngularSpeed);
  }
  for (const JointMotion& j : q.joints) {
    add(QualityCheck::angular_acceleration, std::string(roleName(j.role)),
        j.acceleration.output_peak_time_s, j.acceleration.relative_peak,
        kMaxRelativeAngularAcceleration);
  }
  if (q.hips_horizontal_speed) {
    add(QualityCheck::hips_speed, "hips", q.hips_horizontal_speed->output_peak_time_s,
        q.hips_horizontal_speed->relative_peak, kMaxRelativeHipsSpeed);
  }
  for (const HingeExtension& h : q.hinges) {
    add(QualityCheck::hinge, std::string(roleName(h.role)), h.output_min_time_s, h.beyond_deg,
        kMaxHingeBeyond_deg);
  }
  for (const KneeSwivel& k : q.knees) {
    add(QualityCheck::knee_turn, sideKneeName(k.side), k.output_time_s, k.output_max_turn_deg,
        kMaxKneeTurn_deg);
  }
  add(QualityCheck::penetration, std::string(roleName(q.penetration.role)), q.penetration.time_s,
      q.penetration.depth_m, kMaxPenetration_m);
  if (q.slide.contacts > 0) {
    add(QualityCheck::slide, sideFootName(q.slide.side), q.slide.output_start_s, q.slide.excess_m,
        kMaxSlideExcess_m);
  }
  add(QualityCheck::rate_jump, "", q.warp.max_jump_time_s, q.warp.max_jump, kMaxRateJump);
  if (q.source_seam.loops) {
    add(QualityCheck::loop_seam, std::string(roleName(q.output_seam.worst_role)),
        q.output_seam.end_time_s, q.output_seam.seam_m - q.source_seam.seam_m, kMaxSeamExcess_m);
  }
  return out;
}

} // namespace emotionize
