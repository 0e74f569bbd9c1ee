#pragma once
// Stride (emotion/profile.hpp ActingSettings::stride_factor): for locomotion, the ground a
// walk or run covers is scaled, with the footprints, so an acted sad walk takes shorter steps
// and an angry one longer, at the same count of steps.
//
// Root travel: at every source frame the hips' horizontal displacement from frame 0, d(k),
// becomes factor · d(k); the difference, shift(k) = (factor - 1) · d(k), is added to the
// translation of the hips' top ancestor (the skeleton root, whose translation is model space),
// so the whole body moves with it. Vertical motion is kept.
// Footprints: a contact's footprint moves by the shift at its middle frame (footprintShift), a
// constant over the contact, so a planted foot stays planted (its drift is the source's) and
// consecutive footprints lie factor times as far apart as the hips travel between them.
// Legs: each foot is put (two-bone IK on its leg, the knee folding about its hinge, the foot
// keeping its model orientation) where it was plus its own shift: its footprint's during a
// contact, easing (smoothstep) from one footprint's to the next over the swing between, so the
// leg sweeps the longer or shorter step instead of being pulled onto it at the contact's start.
// The constraint pass (modify/constraints.hpp) then plants the feet on the moved footprints.
// Space: model space; the vertical is verticalAxis of the character's up. Frames are the
// source's (the stride runs before the speed time warp).

#include <vector>

#include <glm/glm.hpp>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/hinge_limits.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// Model-space horizontal shift of the body per source frame; empty when nothing moved.
struct StrideShift {
  std::vector<glm::vec3> per_frame;
};

// Scales the root travel of `clip` in place and carries the legs onto the moved footprints of
// `segmentation`'s contacts (`hinges`: measureHingeLimits of the source, for the knees).
// Factor 1, no mapped hips or no frames change nothing (an empty shift).
[[nodiscard]] StrideShift applyStride(Clip& clip, const HumanoidMapping& mapping,
                                      const Segmentation& segmentation,
                                      const std::vector<HingeLimit>& hinges, double factor);

// The shift at a source frame (rounded, clamped to the clip; zero for an empty shift): where
// an effector target held at that instant moves.
[[nodiscard]] glm::vec3 shiftAt(const StrideShift& shift, double frame);

// Where a footprint moves: the shift at the contact's middle frame. In a `loop`
// (Segmentation::loops) a contact running into the first or last frame is one footprint cut by
// the seam: it moves by the shift at that end, so both halves plant on one footprint (the foot
// lock holds them round the seam, modify/foot_lock.hpp).
[[nodiscard]] glm::vec3 footprintShift(const StrideShift& shift, const FootContact& contact,
                                       bool loop = false);

} // namespace emotionize
