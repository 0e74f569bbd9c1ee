#pragma once
// What kind of action a clip shows: locomotion (the body travels over the floor on
// alternating feet: walks, runs) or an in-place gesture (bow, wave, guide, dance). Profiles
// carry a section per class (emotion/profile.hpp), because acting changes the two differently
// (angry forearms swing more on a walk, less on a bow).
//
// Locomotion needs both:
// - a travelling root: the hips' largest horizontal distance from where they start is at
//   least kLocomotionTravelHeights body heights (a step or two in a gesture travels less);
// - alternating contacts: at least kLocomotionAlternations changes of side between
//   consecutive foot contacts (left, right, left is two), so a clip that slides or is carried
//   over the floor on one planted foot is not a walk.
// Anything else is a gesture. A walk cycle animated in place (no root travel) is a gesture
// here: there is no travel for a stride to scale.
// Space: model space, the vertical from the mapping's character frame (verticalAxis).

#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "segment/segmentation.hpp"

namespace emotionize {

inline constexpr float kLocomotionTravelHeights = 0.5F;
inline constexpr int kLocomotionAlternations = 2;

[[nodiscard]] std::string_view actionClassName(ActionClass action); // "locomotion", "gesture"

// Classifies from the hips' model-space track (empty: no mapped hips, a gesture), the foot
// contacts (sorted by start frame, as the segmenter gives them), the vertical and the body
// height (metres, > 0).
[[nodiscard]] ActionClassification classifyAction(const std::vector<glm::vec3>& hips,
                                                  const std::vector<FootContact>& contacts,
                                                  const glm::vec3& up, float height_m);

} // namespace emotionize
