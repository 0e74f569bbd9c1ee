#pragma once
// The range modifier. For every mapped joint, its local rotation's deviation from the pivot
// (the path-weighted mean local rotation of the frame's period, the mean the range measure
// uses, emotion/amplitude.hpp, at the period's centre, travelling to the neighbours' means with
// the joint's own motion: modify/period_pivot.hpp pathPivotBlend) is scaled:
// the deviation's angle about its own axis, shortest arc, is multiplied by the joint's factor
// (RangeSettings::scaleFor(role)). 1 keeps the joint as it is, 0 holds the pivot (its period's mean
// pose at the centre), 2 doubles every swing. The hips' height is scaled the same way about its
// period mean (bounce_scale), as far as the planted legs can reach (modify/bounce.hpp). Where the
// pivot travels, its travel adds to the swing; each period's factor is adjusted
// (modify/period_factor.hpp) so that the period measures what scaling it about its own mean
// throughout would: the asked factor, as the report measures it (as near as factors in
// [0, 2 · factor] allow: a hold between very different means keeps part of the travel).
// Unmapped joints (fingers, props) and translations other than the hips' are untouched.
// Rotations stay hemisphere-continuous: `clip`'s tracks must be continuous (a valid clip), as
// only the scaled joints are re-aligned.

#include "core/clip.hpp"
#include "emotion/profile.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// `segmentation` tiles `clip`'s frames.
void applyRange(Clip& clip, const HumanoidMapping& mapping, const Segmentation& segmentation,
                const RangeSettings& settings);

// pivot · (pivot⁻¹ · q)^factor, the shortest arc.
[[nodiscard]] glm::quat scaleRotationAbout(const glm::quat& q, const glm::quat& pivot,
                                           double factor);

} // namespace emotionize
