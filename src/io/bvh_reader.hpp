#pragma once
// Reads a BVH motion capture file into one Clip (named after the file's stem).
//
// Hierarchy: every ROOT, JOINT and End Site becomes a joint, parents before children. An End
// Site is kept as a leaf named "<parent>_end" (made unique with a number when that name is
// taken), so end-effector positions exist. Joint names are the rest of the line after
// ROOT/JOINT, so names with spaces ("Bip01 L Thigh") survive. Several ROOTs are allowed.
// Channels: 0 to 6 per joint, any order. Rotations are Euler angles in degrees applied in the
// listed order as intrinsic rotations (CHANNELS ... Zrotation Xrotation Yrotation gives
// R = Rz * Rx * Ry, the BVH convention). Position channels (on any joint) replace the
// matching OFFSET component; joints without position channels keep their OFFSET.
// Clip: rest[j] = OFFSET (metres) with identity rotation; every frame's local transform is
// translation (OFFSET or position channels) + rotation, unit scale. fps = 1 / Frame Time,
// rounded to the nearest integer when within 1e-3 of it (0.0333333 s -> 30 fps), otherwise
// kept exact. Rotations are made hemisphere-continuous; the clip passes Clip::validate().
// Axes: BVH is right-handed like glTF but declares no up axis (most files are +Y up, Blender-
// and FAIR-made ones +Z up). The reader keeps the file's axes and sets
// MotionFile::up_axis_declared = false, so the pipeline turns the character upright
// (pipeline/upright.hpp). MotionFile::bvh keeps the channel layout, End Sites and the unit
// scale for a BVH output (io/bvh_writer.hpp); clip_names holds one "" (BVH names no animation).
//
// Units: the rest skeleton's height is the largest extent of its joint positions' bounding box
// (the largest, not the vertical one, because many rest poses are not upright: the Bandai
// Namco rigs lie along +X and the FAIR captures stand along +Z). The first of metres,
// centimetres and millimetres that puts that height between 0.8 m and 4 m is chosen (the
// three ranges do not overlap). Files in any other unit (CMU's 0.45-inch units: 25.8; the FAIR
// captures: 40 and 45; inches) match none, and are scaled to a nominal 1.7 m height, since a
// plausible human is all later stages need. BvhReadOptions::scale_to_metres overrides the
// detection. MotionFile::notes gets one sentence saying what was chosen and why, and one more
// when the frame rate was rounded.
//
// Errors name "file:line:column" and what was expected: unknown keywords and channel names,
// bad counts, non-numeric and non-finite values, frame lines with the wrong number of values,
// a Frames: count that does not match the frame lines, duplicate joint names, an unexpected
// end of file, a Frame Time outside 0.0001 to 10 s (the rate and everything sized by it, such
// as smoothing kernels, stays bounded). Memory is bounded by the text: nothing is reserved from
// the claimed Frames: count beyond what the remaining text can hold, so a file claiming 10^9
// frames is an error, not an allocation; readBvh reads only a regular file of at most 1 GiB
// (core/bounded_file.hpp). A leading UTF-8 byte order mark is skipped.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/result.hpp"
#include "io/motion_file.hpp"

namespace emotionize {

struct BvhReadOptions {
  std::optional<double> scale_to_metres; // --bvh-scale; unset = detect from the skeleton height
};

// Parses BVH text. displayName is used in error locations ("walk.bvh:14:9: expected a channel
// count"), as MotionFile::path, and its stem names the clip.
Result<MotionFile> parseBvh(std::string_view text, const std::string& displayName,
                            const BvhReadOptions& options);

// Reads and parses the file at `path` (errors are located with path as given).
Result<MotionFile> readBvh(const std::filesystem::path& path, const BvhReadOptions& options);

} // namespace emotionize
