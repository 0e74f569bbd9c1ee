#pragma once
// Arm carriage (emotion/profile.hpp ActingSettings): how the arms are held, as constant
// offsets on both sides.
// - Upper-arm abduction: about the character's forward axis, mirrored per side (positive away
//   from the body), at the upper arms; the forearms and hands follow.
// - Elbow flexion: each forearm turned about its elbow's hinge axis, measured from the source
//   (modify/hinge_limits.hpp), by the angle (positive bends more), so the elbow bends in its
//   own plane whatever the rig's axes; an elbow the source holds straight throughout has no
//   axis to bend about and is left as it is. The chain's hinge limit (limitHinges) runs after
//   this and keeps a negative offset from carrying an elbow past straight.
// Zero angles change nothing.

#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/hinge_limits.hpp"

namespace emotionize {

// `hinges` as measureHingeLimits gives them for the source; only the elbows among them are
// used.
void applyArmCarriage(Clip& clip, const HumanoidMapping& mapping,
                      const std::vector<HingeLimit>& hinges, double elbow_flexion_deg,
                      double abduction_deg);

} // namespace emotionize
