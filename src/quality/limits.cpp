#include "quality/limits.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace emotionize {
namespace {

std::string sideFootName(Side side) {
  return side == Side::left ? "leftFoot" : "rightFoot";
}

std::string sideKneeName(Side side) {
  return side == Side::left ? "leftLowerLeg" : "rightLowerLeg";
}

// printf-style text of at most a line.
template <typename... Args> std::string formatted(const char* format, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, format, args...);
  return text;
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
    // A source that itself turns faster (a pirouette, a rig keyed coarsely) sets its own limit.
    add(QualityCheck::knee_turn, sideKneeName(k.side), k.output_time_s, k.output_max_turn_deg,
        std::max(kMaxKneeTurn_deg, k.source_max_turn_deg));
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

std::string describeBreach(const QualityBreach& b) {
  const double v = b.value;
  const double l = b.limit;
  std::string what;
  switch (b.check) {
  case QualityCheck::angular_speed:
    what = formatted("peak angular speed %.3gx the source's (limit %.3gx)", v, l);
    break;
  case QualityCheck::angular_acceleration:
    what = formatted("peak angular acceleration %.3gx the source's (limit %.3gx)", v, l);
    break;
  case QualityCheck::hips_speed:
    what = formatted("peak horizontal speed %.3gx the source's (limit %.3gx)", v, l);
    break;
  case QualityCheck::hinge:
    what = formatted("%.3g deg past straight and the source's extreme (limit %.3g)", v, l);
    break;
  case QualityCheck::knee_turn:
    what = formatted("knee direction turns %.3g deg in 1/30 s (limit %.3g)", v, l);
    break;
  case QualityCheck::penetration:
    what = formatted("%.3g cm below the source's floor (limit %.3g)", 100.0 * v, 100.0 * l);
    break;
  case QualityCheck::slide:
    what = formatted("planted foot slides %.3g cm more than the source's (limit %.3g)", 100.0 * v,
                     100.0 * l);
    break;
  case QualityCheck::rate_jump:
    what = formatted("time warp rate jumps by %.3g in one frame (limit %.3g)", v, l);
    break;
  case QualityCheck::loop_seam:
    what =
        formatted("loop seam %.3g cm larger than the source's (limit %.3g)", 100.0 * v, 100.0 * l);
    break;
  }
  return (b.joint.empty() ? std::string() : b.joint + ": ") + what +
         formatted(" at %.3f s", b.time_s);
}

} // namespace emotionize
