#pragma once
// Reduces a joint name to what naming conventions agree on: a side and a lower-case core word.
//
// Steps: drop a glTF duplicate suffix ("#12"), a namespace ("mixamorig:", "rig|"), split into
// words at separators, camelCase and letter/digit boundaries ("LHipJoint" -> L Hip Joint,
// "lShldr" -> l Shldr), drop rig prefixes (mixamorig, Bip01/Bip001, J_Bip, DEF, ORG, b_) and
// number words, take the side from the words l/left/r/right (or a glued "left"/"right" at the
// start of an all-lower-case name), and join the rest: "Bip01 L UpperArm" -> {left, "upperarm"},
// "upperarm_twist_01_l" -> {left, "upperarmtwist"}, "spine_03" -> {center, "spine"}.
// A name whose last word is "end" or "nub" marks an end effector (a BVH End Site, "HeadTop_End").

#include <string>
#include <string_view>

#include "mapping/humanoid_role.hpp"

namespace emotionize {

struct NormalizedName {
  Side side = Side::center;
  std::string core;        // lower-case words joined: "forearm", "toebase"; empty if none left
  bool end_marker = false; // an end site / nub, never a main joint
  bool side_clash = false; // both left and right words: the side says nothing
};

[[nodiscard]] NormalizedName normalizeJointName(std::string_view name);

} // namespace emotionize
