#include "pipeline/quality_json.hpp"

#include <string>

#include "quality/limits.hpp"
#include "segment/segmentation_json.hpp"

namespace emotionize {
namespace {

using nlohmann::ordered_json;

constexpr double kCentimetres = 100.0;

ordered_json peakToJson(const PeakComparison& p) {
  return {{"source_peak", p.source_peak},
          {"output_peak", p.output_peak},
          {"speed_up",
           p.source_mean > 0.0 ? ordered_json(p.output_mean / p.source_mean) : ordered_json()},
          {"relative_peak", p.relative_peak},
          {"output_peak_s", p.output_peak_time_s}};
}

ordered_json breachesToJson(const MotionQuality& quality) {
  ordered_json list = ordered_json::array();
  for (const QualityBreach& b : qualityBreaches(quality)) {
    list.push_back({{"check", checkName(b.check)},
                    {"joint", b.joint},
                    {"time_s", b.time_s},
                    {"value", b.value},
                    {"limit", b.limit}});
  }
  return list;
}

ordered_json slideToJson(const FootSlide& slide) {
  ordered_json out = {{"contacts", slide.contacts}};
  if (slide.contacts > 0) {
    out["worst"] = {{"side", sideName(slide.side)},
                    {"source_start_frame", slide.source_start_frame},
                    {"output_start_s", slide.output_start_s},
                    {"source_cm", slide.source_m * kCentimetres},
                    {"output_cm", slide.output_m * kCentimetres},
                    {"excess_cm", slide.excess_m * kCentimetres}};
  }
  return out;
}

} // namespace

ordered_json qualityToJson(const MotionQuality& q) {
  ordered_json out = ordered_json::object();
  out["breaches"] = breachesToJson(q);
  ordered_json joints = ordered_json::object();
  for (const JointMotion& j : q.joints) {
    joints[std::string(roleName(j.role))] = {{"speed", peakToJson(j.speed)},
                                             {"acceleration", peakToJson(j.acceleration)}};
  }
  out["joints"] = std::move(joints);
  if (q.hips_horizontal_speed) {
    out["hips_horizontal_speed"] = peakToJson(*q.hips_horizontal_speed);
  }
  ordered_json hinges = ordered_json::object();
  for (const HingeExtension& h : q.hinges) {
    hinges[std::string(roleName(h.role))] = {
        {"source_min_deg", h.source_min_deg},  {"source_max_deg", h.source_max_deg},
        {"output_min_deg", h.output_min_deg},  {"output_max_deg", h.output_max_deg},
        {"output_min_s", h.output_min_time_s}, {"beyond_deg", h.beyond_deg}};
  }
  out["hinges"] = std::move(hinges);
  ordered_json knees = ordered_json::object();
  for (const KneeSwivel& k : q.knees) {
    knees[std::string(sideName(k.side))] = {{"source_max_deg", k.source_max_turn_deg},
                                            {"output_max_deg", k.output_max_turn_deg},
                                            {"output_s", k.output_time_s}};
  }
  out["knee_turn"] = std::move(knees);
  out["penetration"] = {{"depth_cm", q.penetration.depth_m * kCentimetres},
                        {"joint", roleName(q.penetration.role)},
                        {"output_s", q.penetration.time_s}};
  out["slide"] = slideToJson(q.slide);
  out["warp_rate"] = {{"min", q.warp.min_rate},
                      {"max", q.warp.max_rate},
                      {"max_jump", q.warp.max_jump},
                      {"max_jump_s", q.warp.max_jump_time_s}};
  out["loop"] = {{"source_loops", q.source_seam.loops},
                 {"source_seam_cm", q.source_seam.seam_m * kCentimetres},
                 {"output_seam_cm", q.output_seam.seam_m * kCentimetres},
                 {"output_worst_joint", roleName(q.output_seam.worst_role)}};
  return out;
}

} // namespace emotionize
