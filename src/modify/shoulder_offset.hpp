#pragma once
// Shoulder elevation and protraction (emotion/profile.hpp ActingSettings): the shoulder joints
// (clavicles) turned in the character frame, mirrored per side as posture's shoulders are
// (modify/posture.hpp): elevation about the forward axis (positive raises the outer end),
// protraction about the up axis (positive brings it forward). Unlike posture's shoulders, the
// upper arms keep their orientation (compensated): the point the arm hangs from moves, the
// arm does not swing out. Rigs without mapped shoulder joints are left unchanged. Zero
// angles change nothing.

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

void applyShoulderOffset(Clip& clip, const HumanoidMapping& mapping, double elevation_deg,
                         double protraction_deg);

} // namespace emotionize
