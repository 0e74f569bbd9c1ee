#pragma once
// The motion-quality limits (issue 12's "what must hold") and the breaches of one measurement.
// A breach names the check, the joint (role name, or "" for the clip as a whole), the output
// time it happens at and the measured value against its limit.

#include <string>
#include <vector>

#include "quality/motion_quality.hpp"

namespace emotionize {

// Floors of the relative peaks (motion_quality.hpp): a joint turning 1 degree per 1/30 s, an
// angular velocity changing by that much per 1/30 s, hips moving 10% of body height per second,
// are too slow to be seen as a lurch whatever the source's own peak.
inline constexpr double kAngularSpeedFloor_degps = 30.0;
inline constexpr double kAngularAccelerationFloor_degps2 = 900.0;
inline constexpr double kHipsSpeedFloor = 0.1; // body heights per second

// Limits.
inline constexpr double kMaxRelativeAngularSpeed = 2.0;
inline constexpr double kMaxRelativeAngularAcceleration = 3.0;
inline constexpr double kMaxRelativeHipsSpeed = 1.5;
inline constexpr double kMaxHingeBeyond_deg = 5.0;
inline constexpr double kMaxKneeTurn_deg = 20.0; // per 1/30 s, or the source's own largest
inline constexpr double kMaxPenetration_m = 0.01;
inline constexpr double kMaxSlideExcess_m = 0.005; // beyond the time-warped source's slide
inline constexpr double kMaxRateJump = 0.2;        // rate change per output frame
inline constexpr double kMaxSeamExcess_m = 0.005;  // beyond the source's seam, looping sources

enum class QualityCheck {
  angular_speed,
  angular_acceleration,
  hips_speed,
  hinge,
  knee_turn,
  penetration,
  slide,
  rate_jump,
  loop_seam,
};

// "angular_speed", ...: the names the report and the log use.
[[nodiscard]] const char* checkName(QualityCheck check);

struct QualityBreach {
  QualityCheck check = QualityCheck::angular_speed;
  std::string joint; // role name ("rightUpperLeg"), or "" when the check is about the clip
  double time_s = 0.0;
  double value = 0.0;
  double limit = 0.0;
};

// Every check beyond its limit, in the order of QualityCheck, joints in Role order.
[[nodiscard]] std::vector<QualityBreach> qualityBreaches(const MotionQuality& quality);

// One line for a log: "rightUpperLeg: peak angular speed 6.1x the source's (limit 2x) at 2.37 s".
[[nodiscard]] std::string describeBreach(const QualityBreach& breach);

} // namespace emotionize
