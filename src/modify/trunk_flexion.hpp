#pragma once
// Trunk flexion (emotion/profile.hpp ActingSettings::trunk_flexion_deg): a forward bend of the
// whole trunk, not one joint's. The angle is a pitch about the character's right axis (turned
// with the hips' heading; positive forward), spread evenly over the mapped spine, chest,
// upperChest and neck (modify/posture.hpp applyOffsetGroups), so the neck's top turns by the
// whole angle on any rig; the joints directly below (head, shoulders) keep their orientation,
// as posture's compensate_children does: the head keeps looking where it looked (head pitch is
// posture's own key) and the arms keep hanging. 0 changes nothing.

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

void applyTrunkFlexion(Clip& clip, const HumanoidMapping& mapping, double flexion_deg);

} // namespace emotionize
