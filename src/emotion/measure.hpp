#pragma once
// Measurements of a clip in the domains the modifiers control, and their change between two
// clips (a neutral input and an emotional variant, or two takes). They look only at the clips
// (with their mappings and segmentations), never at profile parameters, so a report built from
// them tells what a modifier did rather than what it was asked to do.
//
// All measures are insensitive to how time is distributed inside a period (a time warp changes
// tempo, not range or posture):
// - tempo: duration, and the main end effector's mean speed (body-space path length /
//   duration);
// - range: per category (A, B, C), the amplitude of each mapped joint's local rotation about
//   its period mean (the mean angle from it), averaged over joints and periods; and the same
//   for the hips' height (+Y, metres). Means and averages are weighted by the path each frame
//   covers, not by time, so a time warp does not change them;
// - posture: the pitch (positive forward) and roll (positive to the character's right) of the
//   head's direction and of the upper spine's direction (top spine joint to neck) in the
//   upright character frame turned with the hips (emotion/body_frame.hpp), degrees: per
//   period the middle of the range the angle covers, averaged over periods.

#include <array>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

struct ClipMeasurements {
  double duration_s = 0.0;
  double effector_speed_mps = 0.0;
  std::array<double, 3> range_amplitude_deg{}; // by RangeCategory; 0 when none is mapped
  double bounce_amplitude_m = 0.0;
  double head_pitch_deg = 0.0;
  double head_roll_deg = 0.0;
  double spine_pitch_deg = 0.0;
  double spine_roll_deg = 0.0;
};

// `segmentation`'s periods lie within `clip`'s frames, one after the other
// (segment/segmentation.hpp periodsWithin: a tiling, or one carried through a time warp).
[[nodiscard]] ClipMeasurements measureClip(const Clip& clip, const HumanoidMapping& mapping,
                                           const Segmentation& segmentation);

} // namespace emotionize
