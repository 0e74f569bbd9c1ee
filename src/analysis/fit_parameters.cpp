#include "analysis/fit_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "emotion/profile_schema.hpp"

namespace emotionize {
namespace {

constexpr double kDegreesPerUnit = 10.0;

struct Row {
  const char* path;
  ParameterKind kind;
  double min;
  double max;
};

// Bounds: what acting plausibly asks for, well inside the schema's ranges, so a fit cannot run
// off to a value the modifiers were not made for.
constexpr Row kRows[] = {
    {"/speed/tempo_factor", ParameterKind::ratio, 0.4, 2.5},
    {"/speed/outgoing_factor", ParameterKind::ratio, 0.5, 2.0},
    {"/speed/hold_factor", ParameterKind::ratio, 0.5, 2.0},
    {"/speed/acceleration_sharpness", ParameterKind::signed_unit, -1.0, 1.0},
    {"/range/scale_A", ParameterKind::ratio, 0.2, 3.0},
    {"/range/scale_B", ParameterKind::ratio, 0.2, 3.0},
    {"/range/scale_C", ParameterKind::ratio, 0.2, 3.0},
    {"/posture/spine/pitch_deg", ParameterKind::angle, -30.0, 30.0},
    {"/posture/head/pitch_deg", ParameterKind::angle, -45.0, 45.0},
    {"/posture/shoulders/roll_deg", ParameterKind::angle, -15.0, 15.0},
    {"/posture/upper_arms/roll_deg", ParameterKind::angle, -20.0, 20.0},
};

FitParameter fromSchema(const Row& row) {
  const auto& schema = profileSchema();
  const auto key = std::find_if(schema.begin(), schema.end(),
                                [&](const ProfileKey& k) { return k.path == row.path; });
  if (key == schema.end() || key->kind != KeyKind::number || row.min < key->min ||
      row.max > key->max) {
    throw std::logic_error(std::string("fit parameter not a number key in its schema range: ") +
                           row.path);
  }
  return {row.path, row.kind, row.min, row.max, key->get, key->set};
}

} // namespace

const std::vector<FitParameter>& fitParameters() {
  static const std::vector<FitParameter> parameters = [] {
    std::vector<FitParameter> out;
    for (const Row& row : kRows) {
      out.push_back(fromSchema(row));
    }
    return out;
  }();
  return parameters;
}

double toCoordinate(const FitParameter& parameter, double value) {
  value = std::clamp(value, parameter.min, parameter.max);
  switch (parameter.kind) {
  case ParameterKind::ratio: return std::log(value);
  case ParameterKind::angle: return value / kDegreesPerUnit;
  case ParameterKind::signed_unit: return value;
  }
  return value;
}

double fromCoordinate(const FitParameter& parameter, double coordinate) {
  double value = coordinate;
  switch (parameter.kind) {
  case ParameterKind::ratio: value = std::exp(coordinate); break;
  case ParameterKind::angle: value = coordinate * kDegreesPerUnit; break;
  case ParameterKind::signed_unit: break;
  }
  return std::clamp(value, parameter.min, parameter.max);
}

double parameterValue(const FitParameter& parameter, const EmotionProfile& profile) {
  return parameter.get(profile).value_or(parameter.kind == ParameterKind::ratio ? 1.0 : 0.0);
}

} // namespace emotionize
