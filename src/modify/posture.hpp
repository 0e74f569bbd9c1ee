#pragma once
// The posture modifier: anatomical offsets (emotion/profile.hpp PostureSettings, degrees in
// the character frame) turned into each joint's local rotation, whatever the rig's joint axes.
//
// At every frame the offset of a group becomes a model-space rotation M about the character's
// upright axes (emotion/body_frame.hpp: the vertical, the levelled facing, turned with the
// hips) and is applied at the group's joints:
// new model orientation = M · (new parent orientation · local). A group spread over n mapped
// joints (the spine over spine, chest, upperChest) applies M^(1/n) at each, so the top of the
// chain turns by M whatever the joint count. With compensate_children, each joint directly
// below the group keeps its original model orientation relative to the unchanged part of the
// body above the group (the thesis's Orientation_child · Mod⁻¹). Translations are untouched.
// `clip`'s rotation tracks must be hemisphere-continuous (a valid clip); the output's are too
// (only the joints whose rotation changed are re-aligned).

#include "core/clip.hpp"
#include "emotion/profile.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

void applyPosture(Clip& clip, const HumanoidMapping& mapping, const PostureSettings& settings);

// The engine under applyPosture, for any groups of roles: each group's offset is applied as
// above (a centre chain spread over its mapped joints, a sided group whole on each side), in
// the order given, with its compensate_children. Other modifiers (trunk flexion, shoulders,
// arm carriage) offset their own groups through it.
struct OffsetGroup {
  std::vector<Role> roles;
  PostureOffset offset;
};
void applyOffsetGroups(Clip& clip, const HumanoidMapping& mapping,
                       const std::vector<OffsetGroup>& groups);

// The model-space rotation of one group's offset on a joint of `side`, for character axes
// (right, up, forward).
[[nodiscard]] glm::quat postureRotation(const PostureOffset& offset, Side side,
                                        const glm::vec3& right, const glm::vec3& up,
                                        const glm::vec3& forward);

} // namespace emotionize
