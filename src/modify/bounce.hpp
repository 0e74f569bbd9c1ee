#pragma once
// The range modifier's bounce: the hips' height scaled about its period mean (bounce_scale),
// each period's factor solved so the period measures the asked amplitude (as the rotations,
// modify/period_factor.hpp), bounded by what the planted legs can reach.
//
// Height is along the vertical (mapping/vertical_axis.hpp: the world axis nearest the
// character's up), in model space, metres; the hips joint is moved along it, nothing else.
//
// Reach: at a frame where a foot is planted (a Segmentation contact), the hips may rise only
// as far as leaves that leg's hip-to-ankle distance at most max(kMaxLegReach x its length, the
// longest the source shows for it), and drop only as far as keeps its knee (thigh and shin as a
// hinge) within kMaxExtraKneeFold of the deepest flexion the source shows for it in its
// contacts: a planted foot can stay where it is without the leg overstretching or the knee
// folding much deeper than the source's own deepest stance. The source's
// own heights always lie within the bounds. Where the asked change goes beyond them, it is
// scaled down (never up, never past zero) by a share that is eased over kReachEaseSeconds on
// both sides (never larger than the frame's own), so a bounded bounce is as smooth as the asked
// one: no kink where a bound starts to hold, no step where a contact begins or ends.
//
// Loops (Segmentation::loops): the change is computed on heights whose end meets their start,
// and the eased share wraps round the seam, so the seam stays the source's.

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

inline constexpr double kMaxLegReach = 0.98;              // of the leg's length (thigh + shin)
inline constexpr double kMaxExtraKneeFold = 0.0872664626; // radians (5 degrees)
inline constexpr double kReachEaseSeconds = 0.25;

// `segmentation` tiles `clip`'s frames; factor >= 0 (1 changes nothing). Without mapped hips
// nothing changes; legs without mapped thigh, shin and foot bound nothing.
void scaleBounce(Clip& clip, const HumanoidMapping& mapping, const Segmentation& segmentation,
                 double factor);

} // namespace emotionize
