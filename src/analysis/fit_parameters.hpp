#pragma once
// The profile parameters the joint fit (analysis/joint_fit.hpp) moves, one row each: which
// profile key (a JSON pointer of emotion/profile_schema.hpp, whose getter and setter the row
// uses), how the fit steps it, and the bounds it keeps to (inside the schema's range). A new
// modifier's parameter joins the fit by adding a row here; nothing else in the fit names a
// parameter.
//
// The fit works in coordinates where one unit is about as large a change everywhere:
// - ratio: a factor (1 = unchanged), stepped in log space;
// - angle: degrees (0 = unchanged), stepped in tens of degrees;
// - signed: a dimensionless value in about [-1, 1] (0 = unchanged), stepped as it is.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "emotion/profile.hpp"

namespace emotionize {

enum class ParameterKind { ratio, angle, signed_unit };

struct FitParameter {
  std::string path; // "/range/scale_A"
  ParameterKind kind = ParameterKind::ratio;
  double min = 0.0; // bounds of the value, not the coordinate
  double max = 0.0;
  std::function<std::optional<double>(const EmotionProfile&)> get; // the schema key's
  std::function<void(EmotionProfile&, double)> set;
};

// The rows, in a fixed order.
[[nodiscard]] const std::vector<FitParameter>& fitParameters();

// The value's fit coordinate, and back (the value clamped to the row's bounds).
[[nodiscard]] double toCoordinate(const FitParameter& parameter, double value);
[[nodiscard]] double fromCoordinate(const FitParameter& parameter, double coordinate);

// The value in `profile` (the identity when it is not set: 1 for ratios, 0 otherwise).
[[nodiscard]] double parameterValue(const FitParameter& parameter, const EmotionProfile& profile);

} // namespace emotionize
