#include "modify/trunk_flexion.hpp"

#include "modify/posture.hpp"

namespace emotionize {

void applyTrunkFlexion(Clip& clip, const HumanoidMapping& mapping, double flexion_deg) {
  PostureOffset offset;
  offset.pitch_deg = flexion_deg;
  offset.compensate_children = true;
  applyOffsetGroups(clip, mapping,
                    {{{Role::spine, Role::chest, Role::upperChest, Role::neck}, offset}});
}

} // namespace emotionize
