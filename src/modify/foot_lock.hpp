#pragma once
// Planted feet after the emotion modifiers: every foot contact of the SOURCE clip (source
// frames) is mapped into output frames through the time warp, and during it the foot is put
// back where the time-warped source had it (ankle position; foot orientation and toe rotation
// too when the rig maps toes) by two-bone IK on thigh, shin and foot: the knee folds about its
// hinge axis (modify/hinge_limits.hpp, within the source's range) and points where the
// time-warped source's knee points (its bend direction, defined however straight the leg is),
// so a nearly straight leg does not spin about itself. The correction fades in and out over
// `blend_frames` output frames on each side of a contact (smoothstep weights, so there is no pop).
// When a planted leg cannot reach, the hips joint is lowered along the vertical (verticalAxis of
// the character's up), softly near the leg's reach; when it would have to fold its knee past
// its hinge's range (LegChain::fold_limit_rad), the hips are raised instead (either by at most
// a quarter of the leg length). Afterwards no foot or toe joint of
// either leg is below the lowest height it has in the source or the time-warped source (the
// source's floor level). A leg with a detached foot (LegChain) is held to its foot throughout.
//
// Only thigh, shin, foot and toe local rotations and the hips joint's local translation change;
// horizontal root motion stays the chain's (the source's retimed by the warp, scaled by a
// stride), so the planted feet and the pelvis move together as in the source when each
// contact's footprint_shift is the stride's.

#include <optional>
#include <string>
#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/chain_ik.hpp"
#include "modify/hinge_limits.hpp"
#include "modify/hold_window.hpp"
#include "modify/time_warp.hpp"
#include "modify/warped_source.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

struct LegChain {
  Side side = Side::left;
  IkChain chain;                 // upperLeg, lowerLeg, foot (or the shin's leaf, below)
  int toes = -1;                 // -1 when the rig maps no toes
  std::optional<HingeAxis> knee; // the knee's hinge (modify/hinge_limits.hpp; without one the
                                 // IK takes the bend plane from the positions)
  // The foot joint when it is not the shin's descendant (a foot driven by an IK control, as in
  // RobotExpressive): the chain then ends at the shin's leaf where the foot is, and at every
  // output frame the pass puts that leaf where the output's foot is (offset as in the
  // time-warped source), as the source's rig did, so scaled legs never come apart from their
  // feet. -1 for an ordinary leg.
  int detached_foot = -1;
  // The deepest flexion a held leg is brought to by moving the pelvis: the knee's hinge range
  // (modify/hinge_limits.hpp). A target closer than that fold reaches raises the pelvis (by at
  // most a quarter of the leg length) instead of folding the knee further.
  float fold_limit_rad = glm::pi<float>();
};

// The legs whose upperLeg, lowerLeg and foot roles are mapped and form a chain (directly or
// through the shin's leaf at a detached foot), with their knees' hinges among `limits`
// (modify/hinge_limits.hpp measureHingeLimits, which finds that leaf).
[[nodiscard]] std::vector<LegChain> legChains(const HumanoidMapping& mapping,
                                              const Skeleton& skeleton,
                                              const std::vector<HingeLimit>& limits);

struct LockedContact {
  FootContact contact;   // as in the source (source frames)
  int leg = -1;          // index into the legs passed in, -1 when not held
  OutputInterval output; // output frames
  std::string not_held;  // why the contact was not held (no leg chain for its side, frames
                         // outside the source, no output frame shows it); empty when held
  // Where the footprint moved with the stride (modify/stride.hpp): the foot is planted at the
  // time-warped source's position plus this model-space offset.
  glm::vec3 footprint_shift{0.0F};
};

// Every contact of the segmentation, in order, with the output frames it is held over or the
// reason it is not.
[[nodiscard]] std::vector<LockedContact> planContacts(const Segmentation& segmentation,
                                                      const std::vector<LegChain>& legs,
                                                      const Clip& source, const TimeWarp& warp);

// The joints the pass reads from the time-warped source (WarpedSource) for `legs`.
[[nodiscard]] std::vector<int> warpedSourceJoints(const std::vector<LegChain>& legs);

// Runs the pass over `output` in place (it must be hemisphere-continuous, as a valid Clip is;
// only the legs' tracks are re-aligned afterwards), holding the contacts of `locked`. For a
// `loop` (the output's first and last frames show the same instant of the
// cycle; Segmentation::loops) the holds wrap round the seam, so both ends are held alike and the
// output's seam is the source's. `loop_shift` is the stride's shift at the last frame: a hold
// reaching round the seam is planted that much nearer (or further) along, where the cycle's
// other end has the footprint.
void lockFeet(Clip& output, const Clip& source, const WarpedSource& warped,
              const HumanoidMapping& mapping, const std::vector<LegChain>& legs,
              const std::vector<LockedContact>& locked, int blend_frames, bool loop,
              const glm::vec3& loop_shift = glm::vec3(0.0F));

} // namespace emotionize
