#pragma once
// Maps joints onto roles by the shape of the rig alone, for rigs whose names say nothing
// (unnamed glTF nodes, "joint_12"):
// - hips: the first joint with three or more significant branches (a branch reaching at least
//   a tenth as far as the longest) one of which holds the upper branching joint; the legs are
//   the two other branches most alike in reach (a tail is left out);
// - the upper branching joint: the first joint in that branch with three or more significant
//   branches; the head branch continues the hips-to-chest direction, the arms are the two
//   others most alike; the head is where the head chain ends or branches (eyes, jaw);
// - along a limb (following the farthest-reaching child, collapsing joints that sit on their
//   parent, skipping end markers) the upper and lower bones are the consecutive pair with the
//   largest summed length among the first two, so a clavicle or a pelvis side bone in front
//   is skipped (and becomes the shoulder on arms); the end (hand, foot) follows, toes after;
// - sides from geometry: a chain is on the right when it lies along BodyAxes::right of the
//   side-independent axes (mapping/character_frame.hpp).
// Every role found has MatchSource::structure; the torso is left to assignTorso.

#include <string>
#include <vector>

#include "mapping/humanoid_mapping.hpp"
#include "mapping/rig_view.hpp"

namespace emotionize {

struct StructuralMapping {
  RoleAssignments roles{};
  std::vector<std::string> problems; // why roles are missing: "no joint branches into ..."
};

[[nodiscard]] StructuralMapping mapByStructure(const RigView& rig);

} // namespace emotionize
