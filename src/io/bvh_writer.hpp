#pragma once
// Writes a clip as BVH text (the inverse of io/bvh_reader.hpp).
//
// With the layout of a BVH input (io/bvh_layout.hpp): the input's hierarchy (joint order, names,
// End Sites), each joint's channels in their order, and its units (every length divided by
// layout.scale_to_metres), so a neutral round trip gives the input's values back (within the
// float precision of the clip: ~1e-5 of a unit or degree).
// Without one (glTF input): every joint of the skeleton in its order, roots as ROOT, leaves as
// JOINTs without children; every joint gets "Zrotation Yrotation Xrotation", and roots and joints
// whose translation leaves their rest (by more than 1e-6 m in some frame) get "Xposition
// Yposition Zposition" first; lengths in metres. A joint's parents' scale is baked into its
// offsets (BVH has no scale; uniform scale is exact, non-uniform scale is taken as its x).
//
// Rotations: the Euler angles, in degrees, of the joint's local rotation in its channel order,
// applied as intrinsic rotations (R = R1 * R2 * R3 for channels 1 2 3, the BVH convention);
// a joint with fewer than three rotation channels gets the angles about its own axes of the
// rotation decomposed in that order (exact when the clip only turns it about them). Of the
// equivalent spellings (the twin solution, angles +-360) each frame takes the one whose angles
// lie in the channels' ranges in the input (layout.angles_deg), nearest the previous frame's,
// starting from the input's first-frame angles (or zero): so a file that wraps at +-180 stays
// wrapped, one that unwinds a turn stays unwound, and angles outside the input's range (a
// variant swings further) continue the track. In gimbal lock (the middle angle at +-90 degrees)
// the last angle is 0, as exporters write it, and the first takes the whole turn. Precision: the
// clip's float quaternions give about 1e-5 degrees, divided by the cosine of the middle angle
// (Euler angles are that ill-conditioned near gimbal lock). Frame Time is 1 / fps (9 significant
// digits). Other numbers have 6 decimals (trailing zeros dropped).
//
// Errors: a joint whose rotation channels repeat an axis, a clip without frames, a clip whose
// joint count differs from the layout's.

#include <vector>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "io/bvh_layout.hpp"

namespace emotionize {

[[nodiscard]] Result<std::vector<unsigned char>> encodeBvh(const Clip& clip,
                                                           const BvhLayout* layout);

} // namespace emotionize
