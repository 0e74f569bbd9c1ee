#include "segment/segmentation_json.hpp"

#include "segment/action_class.hpp"

namespace emotionize {

std::string_view periodCategoryName(PeriodCategory category) {
  switch (category) {
  case PeriodCategory::outgoing: return "outgoing";
  case PeriodCategory::incoming: return "incoming";
  case PeriodCategory::hold: return "hold";
  }
  return "hold";
}

std::string_view sideName(Side side) {
  switch (side) {
  case Side::left: return "left";
  case Side::right: return "right";
  case Side::center: return "center";
  }
  return "center";
}

nlohmann::ordered_json segmentationToJson(const Segmentation& segmentation, const Clip& clip) {
  using nlohmann::ordered_json;
  const int joint = segmentation.main_effector_joint;
  ordered_json effector = ordered_json::object();
  effector["role"] = roleName(segmentation.main_effector);
  effector["joint"] = joint >= 0 && joint < clip.jointCount()
                          ? ordered_json(clip.skeleton.names[joint])
                          : ordered_json(nullptr);

  ordered_json periods = ordered_json::array();
  for (const Period& p : segmentation.periods) {
    ordered_json entry = ordered_json::object();
    entry["start_frame"] = p.start_frame;
    entry["end_frame"] = p.end_frame;
    entry["start_s"] = clip.timeOf(p.start_frame);
    entry["end_s"] = clip.timeOf(p.end_frame);
    entry["category"] = periodCategoryName(p.category);
    entry["peak_speed_mps"] = static_cast<double>(p.peak_speed_mps);
    entry["path_length_m"] = static_cast<double>(p.path_length_m);
    periods.push_back(std::move(entry));
  }

  ordered_json contacts = ordered_json::array();
  for (const FootContact& c : segmentation.contacts) {
    ordered_json entry = ordered_json::object();
    entry["side"] = sideName(c.side);
    entry["start_frame"] = c.start_frame;
    entry["end_frame"] = c.end_frame;
    entry["start_s"] = clip.timeOf(c.start_frame);
    entry["end_s"] = clip.timeOf(c.end_frame);
    contacts.push_back(std::move(entry));
  }

  ordered_json out = ordered_json::object();
  out["main_effector"] = std::move(effector);
  out["periods"] = std::move(periods);
  out["foot_contacts"] = std::move(contacts);
  ordered_json action = ordered_json::object();
  action["class"] = actionClassName(segmentation.action.action);
  action["travel_m"] = static_cast<double>(segmentation.action.travel_m);
  action["contact_alternations"] = segmentation.action.contact_alternations;
  out["action"] = std::move(action);
  return out;
}

} // namespace emotionize
