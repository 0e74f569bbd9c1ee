#pragma once
// The naming conventions emotionize knows, as one table from a normalized core word
// (mapping/name_normalizer.hpp) to a body part. Covered: Mixamo, 3ds Max Biped, CMU-style BVH,
// Bandai Namco, Poser/Daz, Unreal mannequin, Blender/rigify, VRM/Unity humanoid and VRoid.
// Words not in the table (fingers, twist bones, eyes, props, "joint") name no part, so extra
// joints are never mistaken for main ones.

#include <optional>
#include <string_view>

#include "mapping/humanoid_role.hpp"

namespace emotionize {

enum class BodyPart {
  hips,
  spine, // any torso joint between hips and neck: spine, abdomen, lower back, torso
  chest,
  upperChest,
  neck,
  head,
  shoulder,           // clavicle, collar
  shoulderOrUpperArm, // "Shoulder": a clavicle for Mixamo/VRM, the upper arm for CMU-style rigs
  upperArm,
  lowerArm,
  hand,
  palm, // a metacarpal (RobotExpressive's Palm1..3): the hand when the rig has no hand joint
  upperLeg,
  lowerLeg,
  foot,
  toes,
};

struct NamedPart {
  BodyPart part;
  Side side;
};

// The part a joint's name says it is, or nothing. Center parts need a name without a side,
// limb parts need exactly one side ("hip" is the hips, "LeftHip" an upper leg).
[[nodiscard]] std::optional<NamedPart> partFromName(std::string_view jointName);

} // namespace emotionize
