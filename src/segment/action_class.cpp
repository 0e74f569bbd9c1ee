#include "segment/action_class.hpp"

#include <algorithm>

namespace emotionize {

std::string_view actionClassName(ActionClass action) {
  switch (action) {
  case ActionClass::locomotion: return "locomotion";
  case ActionClass::gesture: return "gesture";
  }
  return "gesture";
}

ActionClassification classifyAction(const std::vector<glm::vec3>& hips,
                                    const std::vector<FootContact>& contacts, const glm::vec3& up,
                                    float height_m) {
  ActionClassification result;
  float travel = 0.0F;
  for (const glm::vec3& p : hips) {
    const glm::vec3 offset = p - hips.front();
    travel = std::max(travel, glm::length(offset - glm::dot(offset, up) * up));
  }
  result.travel_m = travel;
  for (size_t i = 1; i < contacts.size(); ++i) {
    if (contacts[i].side != contacts[i - 1].side) {
      ++result.contact_alternations;
    }
  }
  const bool travels = height_m > 0.0F && travel >= kLocomotionTravelHeights * height_m;
  result.action = travels && result.contact_alternations >= kLocomotionAlternations
                      ? ActionClass::locomotion
                      : ActionClass::gesture;
  return result;
}

} // namespace emotionize
