#pragma once
// Maps joints onto roles by their names (mapping/naming_presets.hpp), using the hierarchy only
// to pick among several joints that name the same part:
// - joints with children win over leaves (a mesh node "Leg.L" beside the joint "LowerLeg.L"),
//   then the earlier joint (an ancestor before its descendants);
// - every pick lies in the tree of the named hips (a stray "Hand.L" mesh at the scene root is
//   not a hand);
// - a limb is read as a chain: the upper part is an ancestor of the lower part, the end (hand,
//   foot) a descendant when one exists, a "Shoulder" is the clavicle when an upper arm is named
//   below it and the upper arm otherwise (CMU-style LeftCollar/LeftShoulder/LeftElbow), and a
//   palm stands in for a missing hand.
// Sets hips, head and the limb roles, all with MatchSource::name; the torso is left to
// assignTorso (mapping/torso.hpp).

#include "mapping/humanoid_mapping.hpp"
#include "mapping/rig_view.hpp"

namespace emotionize {

[[nodiscard]] RoleAssignments mapByNames(const RigView& rig);

} // namespace emotionize
