#pragma once
// The body seen from the side, as the filmstrip draws it: a stick figure over the mapped
// humanoid roles (hips, spine to head, shoulders to hands, thighs to toes), each role joined to
// its nearest mapped ancestor role, projected on the plane of the character's forward and up
// axes (mapping.frame).
//
// Space: metres in that plane, x along forward, y along up, origin at the model origin (root
// motion included; the drawing centres each pose on its hips).

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

struct SideViewBone {
  glm::vec2 from{0.0F};
  glm::vec2 to{0.0F};
  Side side = Side::center;
  double depth = 0.0; // along the character's right: bones further from the viewer draw first
};

struct SideViewPose {
  std::vector<SideViewBone> bones; // far side first
  glm::vec2 hips{0.0F};
  // Where the head is drawn: 0.1 m beyond the head joint, along the bone into it.
  std::optional<glm::vec2> head_centre;
  std::optional<glm::vec2> left_foot; // the mapped foot joints, when mapped
  std::optional<glm::vec2> right_foot;
};

// The pose at `frame` (fractional, clamped to the clip).
[[nodiscard]] SideViewPose sideViewPose(const Clip& clip, const HumanoidMapping& mapping,
                                        double frame);

// The height (along up) of the lowest mapped foot or toe joint over every frame: the floor the
// filmstrip draws. 0 when no foot is mapped.
[[nodiscard]] float floorHeight(const Clip& clip, const HumanoidMapping& mapping);

} // namespace emotionize
