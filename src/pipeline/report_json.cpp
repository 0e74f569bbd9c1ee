#include "pipeline/report_json.hpp"

#include <cmath>

#include "pipeline/quality_json.hpp"
#include "segment/action_class.hpp"
#include "segment/segmentation_json.hpp"

namespace emotionize {
namespace {

using nlohmann::ordered_json;

// `value` at `decimals` decimal places: the fixed precision the report gives a quantity
// (times and ratios 4, centimetres and degrees of the constraint pass 3).
double roundTo(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

ordered_json ratio(double before, double after, const char* unit) {
  ordered_json out;
  out[std::string("before_") + unit] = roundTo(before, 4);
  out[std::string("after_") + unit] = roundTo(after, 4);
  out["ratio"] = before > 1e-9 ? ordered_json(roundTo(after / before, 4)) : nullptr;
  return out;
}

ordered_json difference(double before, double after) {
  return {{"before", roundTo(before, 4)},
          {"after", roundTo(after, 4)},
          {"change", roundTo(after - before, 4)}};
}

ordered_json periodsToJson(const std::vector<PeriodTiming>& periods) {
  ordered_json list = ordered_json::array();
  for (const PeriodTiming& p : periods) {
    list.push_back({{"category", periodCategoryName(p.category)},
                    {"source_start_s", roundTo(p.source_start_s, 4)},
                    {"source_end_s", roundTo(p.source_end_s, 4)},
                    {"output_start_s", roundTo(p.output_start_s, 4)},
                    {"output_end_s", roundTo(p.output_end_s, 4)},
                    {"time_factor",
                     p.time_factor ? ordered_json(roundTo(*p.time_factor, 4)) : ordered_json()}});
  }
  return list;
}

ordered_json driftToJson(const DriftCm& drift) {
  return {{"source", roundTo(drift.source, 3)},
          {"before", roundTo(drift.before, 3)},
          {"after", roundTo(drift.after, 3)}};
}

ordered_json targetToJson(const TargetOutcome& target) {
  ordered_json entry;
  entry["effector"] = std::string(roleName(target.effector));
  entry["source_time_s"] = target.source_time_s;
  if (target.skipped) {
    entry["skipped"] = *target.skipped;
  }
  if (target.held) {
    const HoldErrors& errors = target.held->errors;
    entry["output_frame"] = target.held->output_frame;
    entry["output_time_s"] = target.held->output_time_s;
    entry["position_error_cm"] = {{"before", roundTo(errors.position_before_cm, 3)},
                                  {"after", roundTo(errors.position_after_cm, 3)}};
    entry["orientation_error_deg"] = {{"before", roundTo(errors.orientation_before_deg, 3)},
                                      {"after", roundTo(errors.orientation_after_deg, 3)}};
  }
  return entry;
}

ordered_json contactToJson(const ContactOutcome& contact) {
  ordered_json entry;
  entry["side"] = sideName(contact.side);
  entry["source_frames"] = {contact.source_first, contact.source_last};
  if (contact.not_held) {
    entry["not_held"] = *contact.not_held;
  }
  if (contact.held) {
    const HeldContact& held = *contact.held;
    entry["output_frames"] = {held.output_first, held.output_last};
    entry["drift_cm"] = driftToJson(held.drift);
    entry["max_target_error_mm"] = roundTo(held.max_target_error_mm, 3);
    entry["max_correction_deg"] = roundTo(held.max_correction_deg, 3);
    entry["pelvis_lowered_cm"] = roundTo(held.pelvis_lowered_cm, 3);
  }
  return entry;
}

} // namespace

ordered_json measuredToJson(const ClipMeasurements& before, const ClipMeasurements& after) {
  ordered_json tempo = ratio(before.duration_s, after.duration_s, "s");
  tempo["effector_speed"] = ratio(before.effector_speed_mps, after.effector_speed_mps, "mps");
  ordered_json range;
  for (const RangeCategory c : {RangeCategory::A, RangeCategory::B, RangeCategory::C}) {
    const auto i = static_cast<size_t>(c);
    range[std::string(categoryName(c))] =
        ratio(before.range_amplitude_deg[i], after.range_amplitude_deg[i], "deg");
  }
  range["bounce"] = ratio(before.bounce_amplitude_m, after.bounce_amplitude_m, "m");
  ordered_json posture;
  posture["head_pitch_deg"] = difference(before.head_pitch_deg, after.head_pitch_deg);
  posture["head_roll_deg"] = difference(before.head_roll_deg, after.head_roll_deg);
  posture["spine_pitch_deg"] = difference(before.spine_pitch_deg, after.spine_pitch_deg);
  posture["spine_roll_deg"] = difference(before.spine_roll_deg, after.spine_roll_deg);
  return {{"tempo", tempo}, {"range", range}, {"posture", posture}};
}

ordered_json constraintsToJson(const ConstraintResult& result) {
  ordered_json json;
  json["enabled"] = true;
  if (result.skipped) {
    json["skipped"] = *result.skipped;
    return json;
  }
  json["blend_frames"] = result.blend_frames;
  ordered_json targets = ordered_json::array();
  for (const TargetOutcome& target : result.effector_targets) {
    targets.push_back(targetToJson(target));
  }
  json["effector_targets"] = std::move(targets);
  json["contact_count"] = result.contact_count;
  json["mean_drift_cm"] = driftToJson(result.mean_drift);
  if (result.hips_path) {
    json["hips_path_m"] = {{"source", roundTo(result.hips_path->source, 4)},
                           {"output", roundTo(result.hips_path->output, 4)}};
  }
  ordered_json contacts = ordered_json::array();
  for (const ContactOutcome& contact : result.contacts) {
    contacts.push_back(contactToJson(contact));
  }
  json["contacts"] = std::move(contacts);
  return json;
}

ordered_json emotionToJson(const std::string& output, const std::string& animation,
                           const EmotionSummary& summary,
                           const std::optional<ConstraintResult>& constraints,
                           const std::optional<MotionQuality>& quality,
                           const FeatureVector& perceptual) {
  ordered_json json;
  json["output"] = output;
  json["animation"] = animation;
  json["profile"] = {{"name", summary.profile_name},
                     {"file", summary.profile_file},
                     {"source", summary.profile_source},
                     {"action_class", actionClassName(summary.action_class)},
                     {"section", summary.section_applied
                                     ? ordered_json(actionClassName(summary.action_class))
                                     : ordered_json(nullptr)}};
  json["intensity"] = summary.intensity;
  ordered_json domains = ordered_json::array();
  for (const Domain d : summary.domains) {
    domains.push_back(domainName(d));
  }
  json["domains"] = std::move(domains);
  json["fps"] = {{"before", summary.fps_before}, {"after", summary.fps_after}};
  json["duration_s"] = {{"before", roundTo(summary.duration_before_s, 4)},
                        {"after", roundTo(summary.duration_after_s, 4)}};
  json["periods"] = periodsToJson(summary.periods);
  json["measured"] = measuredToJson(summary.measured_before, summary.measured_after);
  if (constraints) {
    json["constraints"] = constraintsToJson(*constraints);
  }
  if (quality) {
    json["quality"] = qualityToJson(*quality);
  }
  json["perceptual"] = perceptualToJson(perceptual);
  return json;
}

ordered_json perceptualToJson(const FeatureVector& change) {
  const FeatureVector scaled = scaleChange(change);
  ordered_json json = ordered_json::object();
  for (const FeatureInfo& info : featureTable()) {
    const auto f = static_cast<size_t>(info.feature);
    json[std::string(info.name)] = {{"change", roundTo(change[f], 4)},
                                    {"scaled", roundTo(scaled[f], 3)}};
  }
  return json;
}

} // namespace emotionize
