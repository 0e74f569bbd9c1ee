#include "modify/shoulder_offset.hpp"

#include "modify/posture.hpp"

namespace emotionize {

void applyShoulderOffset(Clip& clip, const HumanoidMapping& mapping, double elevation_deg,
                         double protraction_deg) {
  PostureOffset offset;
  offset.roll_deg = elevation_deg;
  offset.yaw_deg = protraction_deg;
  offset.compensate_children = true;
  applyOffsetGroups(clip, mapping, {{{Role::leftShoulder, Role::rightShoulder}, offset}});
}

} // namespace emotionize
