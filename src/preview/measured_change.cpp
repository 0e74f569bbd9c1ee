#include "preview/measured_change.hpp"

namespace emotionize {
namespace {

std::optional<double> number(const nlohmann::ordered_json& node, const char* a, const char* b,
                             const char* c = nullptr) {
  const nlohmann::ordered_json* at = &node;
  for (const char* key : {a, b, c}) {
    if (key == nullptr) {
      break;
    }
    if (!at->is_object() || !at->contains(key)) {
      return std::nullopt;
    }
    at = &(*at)[key];
  }
  return at->is_number() ? std::optional<double>(at->get<double>()) : std::nullopt;
}

} // namespace

MeasuredChange measuredChangeFrom(const nlohmann::ordered_json& measured) {
  MeasuredChange out;
  out.duration_ratio = number(measured, "tempo", "ratio");
  out.effector_speed_ratio = number(measured, "tempo", "effector_speed", "ratio");
  out.range_ratio = {number(measured, "range", "A", "ratio"),
                     number(measured, "range", "B", "ratio"),
                     number(measured, "range", "C", "ratio")};
  out.head_pitch_change_deg = number(measured, "posture", "head_pitch_deg", "change").value_or(0.0);
  out.spine_pitch_change_deg =
      number(measured, "posture", "spine_pitch_deg", "change").value_or(0.0);
  return out;
}

} // namespace emotionize
