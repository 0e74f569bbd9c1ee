#pragma once
// Turns the clips of an input whose format declares no up axis (BVH) so the character stands
// along +Y and faces +Z, glTF's convention, before anything else looks at them.
//
// The up axis comes from --up (y or z) or, with auto, from the character's body axes
// (mapping/character_frame.hpp: feet to head, and the way feet and knees point) in the pose
// the animation shows, its first frame (or, when that is no standing pose, the pose the mapping
// measured its frame in), snapped to the nearest signed axis; the facing is the forward axis
// snapped to the nearest axis perpendicular to it. So the animation is what ends up +Y up and
// facing +Z, also for a file that keeps a Y-up rest pose and lays the character down by the
// root's rotation. An input already +Y up is left
// as it is (facing included). Otherwise one axis-aligned rotation takes up to +Y and forward to +Z
// (a Z-up, -Y-facing file, Blender's convention, turns by -90 degrees about X); when the facing is
// unknown (guessed by the mapping, or the rig is not mapped) the shortest turn from up to +Y is
// used. The rotation is applied to every root joint's rest transform and every frame, so local
// transforms below the roots do not change. A rig that cannot be mapped is left as it is under
// auto; the mapping's error is reported later by the pipeline.
//
// Returns the report's "orientation" object: {"up": "+z", "forward": "-y" (or null when
// unknown), "how": "detected" | "--up z" | "--up y", "turned": bool, "rotation_xyzw": [x,y,z,w]}.

#include <nlohmann/json.hpp>

#include "io/motion_file.hpp"
#include "mapping/joint_mapper.hpp"

namespace emotionize {

enum class UpAxis { detect, y, z };

[[nodiscard]] nlohmann::ordered_json turnUpright(MotionFile& file, UpAxis up,
                                                 const MappingOverrides& overrides);

} // namespace emotionize
