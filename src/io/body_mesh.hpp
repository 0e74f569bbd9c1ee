#pragma once
// A procedural body for a skeleton that comes without one (BVH input), so any glTF viewer shows
// a figure: one low-poly capsule (a hexagonal prism with pointed ends) per bone.
//
// A bone is a joint with a parent whose rest position lies more than 1 cm from the parent's,
// and whose offset from the parent stays within 1 cm of the rest offset in every frame of every
// clip (a root-to-hips link whose hips carry the root motion is no rigid bone). Its capsule runs
// from the parent's position towards the joint's, at least kMinCapsuleFraction of the body
// height long (a shorter bone's capsule reaches past the joint), has a radius proportional to
// its length (clamped to 0.5..5 cm), and is skinned rigidly (weight 1) to the parent joint,
// which is the joint that carries the bone's rotation.
// A joint that carries no bone because all its children sit on it (CMU's hips, whose hip and
// back joints start at the hips) gets a capsule towards its nearest descendant away from it
// (through links that keep their offsets), skinned to it.
// Tips (BodyProportions::tips) give the joints that end the body a part of their own where no
// bone starts at them (the Bandai Namco rigs' head, hands and toes end in zero-length End
// Sites): a capsule of the given length and radius from the joint onwards, along the bone from
// its parent into it, skinned to the joint. Space: model space of the rest pose (the bind
// pose), metres, +Y up.
// Triangles wind counter-clockwise seen from outside; normals are unit length and point outwards.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <span>

#include "core/clip.hpp"

namespace emotionize {

struct BodyMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint16_t> joints;  // one skin joint (= skeleton joint index) per vertex
  std::vector<std::uint32_t> indices; // three per triangle
};

inline constexpr float kMinCapsuleFraction = 0.02F;

struct BodyTip {
  int joint = -1;
  float length_m = 0.0F;
  float radius_m = 0.0F;
};

struct BodyProportions {
  float height_m = 0.0F;     // 0 = the rest skeleton's largest extent
  std::vector<BodyTip> tips; // see above
};

// Bones of `skeleton`, whose motion the clips give (every clip has this skeleton), and the
// tips. Empty when there is no bone. keptOffsets[j] (when given) tells that the caller already
// knows joint j's offset stays within 1 cm of its rest offset in every frame of every clip, so the
// frames are not searched again for it.
[[nodiscard]] BodyMesh buildBodyMesh(const Skeleton& skeleton, std::span<const Clip> clips,
                                     const BodyProportions& proportions = {},
                                     const std::vector<bool>& keptOffsets = {});

} // namespace emotionize
