#pragma once
// The joint hierarchy of a clip.
//
// Rules (checked by validate()):
// - names are unique and non-empty;
// - parents[i] < i for every joint (a flat array where every parent precedes its child, so
//   local-to-model is one forward pass), or -1 for a root; several roots are allowed;
// - rest[i] is joint i's local transform (relative to its parent) in the rest pose, with a
//   unit quaternion.
// A joint may be a bone of a rig, an End Site of a BVH (a leaf that only positions an end
// effector), or any other node of a glTF scene.

#include <optional>
#include <string>
#include <vector>

#include "core/transform.hpp"

namespace emotionize {

struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<Transform> rest;

  [[nodiscard]] int size() const { return static_cast<int>(names.size()); }
  // Index of the joint with this exact name, or -1.
  [[nodiscard]] int find(const std::string& name) const;
  [[nodiscard]] std::vector<int> children(int joint) const;
  // Appends a joint and returns its index. The parent must already exist (or be -1).
  int add(std::string name, int parent, const Transform& restLocal);

  // A message naming the first broken rule, or nothing when the skeleton is valid.
  [[nodiscard]] std::optional<std::string> validate() const;
};

} // namespace emotionize
