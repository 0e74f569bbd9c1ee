#pragma once
// The torso roles (spine, chest, upperChest, neck) from the hierarchy between hips and head,
// once hips, head and the upper arms are known. The joints strictly between hips and head are
// split where the neck starts: at the first joint named as a neck, else just above the joint
// where the arms branch off. Below that: spine = first, chest = second, upperChest = the last
// when there are three or more (the one carrying the arms, as VRM's upperChest). Above: neck
// = the first. A joint whose name says torso or neck is MatchSource::name, else structure.
// Roles already assigned, and joints already used by another role, are left alone.

#include "mapping/humanoid_mapping.hpp"
#include "mapping/rig_view.hpp"

namespace emotionize {

void assignTorso(const RigView& rig, RoleAssignments& roles);

} // namespace emotionize
