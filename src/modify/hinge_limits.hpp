#pragma once
// Knees and elbows as hinges: each one's rotation axis, found once from the source clip, and
// the flexion range the source uses, so that modifiers and IK never bend them past straight
// (or past the source's own extremes by more than kHingeMarginRad).
//
// A hinge is the chain upper -> lower -> end (thigh, shin, foot; upper arm, forearm, hand). A
// rig whose end is not the lower joint's descendant (RobotExpressive's feet are IK controls
// under the root, and its shins end in a leaf joint where the foot is) has the chain end at
// that leaf instead: the lower joint's descendant nearest the end joint in the source (on
// average within a tenth of the lower bone), the end joint recorded as `detached_end`.
// Its axis is fixed in the lower joint's frame (as ozz-animation's IKTwoBoneJob takes the mid
// joint's axis from the rig): the mean over the source's frames of the bend normal
// cross(upper bone, lower bone) (unit bones), expressed in the lower joint's frame, so frames
// that bend more weigh more and a straight frame adds nothing. A hinge the source hardly bends
// (that mean below sin 5 degrees) gets the anatomical axis instead, the one the quality
// measure falls back on too (quality/hinge.hpp): at the first frame, a knee bends the shin
// back (axis -right), an elbow the forearm forward (+right), in the character frame. Flexion
// as in modify/hinge.hpp: positive the way the source bends (or the anatomical way).
//
// Allowed range: on the extension side, straight (flexion 0), or, for a source that itself
// bends its hinge past straight, its own extreme. On the flexion side,
// the larger of the source's max + margin and kHingeFoldRad, an anatomical fold. Between them
// range scaling may take a joint further than the source does, as the profile asks (a happy
// forearm swings wider, straightening more); only passing straight is unnatural.
//
// Space: transforms are model space (core/pose.hpp); angles in radians.

#include <optional>
#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/chain_ik.hpp"
#include "modify/hinge.hpp"

namespace emotionize {

// How far past the source's deepest flexion a hinge may always fold, and the width of the soft
// approach to each limit.
inline constexpr float kHingeMarginRad = 0.0872664626F; // 5 degrees
// The fold any knee or elbow may take, whatever the source shows.
inline constexpr float kHingeFoldRad = 2.61799388F; // 150 degrees

struct HingeLimit {
  Role role = Role::leftLowerLeg; // the lower joint's role (knee or elbow)
  IkChain chain;               // upper, lower and the end joint or the lower joint's leaf (above)
  int detached_end = -1;       // the mapped end joint when it is not the lower joint's descendant
  HingeAxis axis;              // in the lower joint's frame, with the allowed flexion range
  float source_min_rad = 0.0F; // the source's extremes of flexion over the clip
  float source_max_rad = 0.0F;
};

// The mapped knees and elbows of `source` that form a chain (directly or through a detached
// end's leaf), each with its axis (measured, or anatomical for a hinge held nearly straight).
[[nodiscard]] std::vector<HingeLimit> measureHingeLimits(const Clip& source,
                                                         const HumanoidMapping& mapping);

// `flexion` kept within the hinge's range: unchanged up to a margin's width before each limit
// (or up to the source's own extreme, if that is closer to the limit: the source's own values
// never change), then approaching the limit smoothly (value and slope continuous), never past.
[[nodiscard]] float limitFlexion(const HingeLimit& hinge, float flexion);

// Turns each hinge's lower joint about its axis, frame by frame, so its flexion is
// limitFlexion of what it was. Only the lower joints' local rotations change (they stay
// hemisphere-continuous). Run after range and posture, which scale and offset rotations
// without knowing about hinges.
void limitHinges(Clip& clip, const std::vector<HingeLimit>& limits);

} // namespace emotionize
