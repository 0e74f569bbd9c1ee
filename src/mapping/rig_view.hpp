#pragma once
// A read-only view of a skeleton in one pose, with what every mapping step asks of it:
// children, ancestry, model-space joint positions, end markers and subtree reach.
//
// Space: positions are model space (the clip's origin, metres, +Y up) of the pose the view was
// built from (the first frame, or the rest pose of a clip without frames).

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/clip.hpp"

namespace emotionize {

class RigView {
public:
  RigView(const Skeleton& skeleton, std::span<const Transform> localPose);

  // The first frame of the clip, or its rest pose when it has no frames.
  [[nodiscard]] static RigView firstFrame(const Clip& clip);
  [[nodiscard]] static RigView restPose(const Skeleton& skeleton);

  [[nodiscard]] const Skeleton& skeleton() const { return *skeleton_; }
  [[nodiscard]] int size() const { return skeleton_->size(); }
  [[nodiscard]] int parent(int joint) const { return skeleton_->parents[joint]; }
  [[nodiscard]] const std::vector<int>& children(int joint) const { return children_[joint]; }
  [[nodiscard]] const glm::vec3& position(int joint) const { return positions_[joint]; }
  // An end site or nub by its name: it positions an end effector and is no joint of its own.
  [[nodiscard]] bool isEndMarker(int joint) const { return end_marker_[joint]; }
  // Children that are not end markers.
  [[nodiscard]] std::vector<int> jointChildren(int joint) const;
  // True when `ancestor` is `joint` or above it.
  [[nodiscard]] bool isAncestorOrSelf(int ancestor, int joint) const;
  [[nodiscard]] int root(int joint) const;
  // Largest distance from `from`'s position to any joint of `joint`'s subtree (itself included).
  [[nodiscard]] float reach(int from, int joint) const;
  // `joint` and every joint below it (in no particular order).
  [[nodiscard]] std::vector<int> subtree(int joint) const;
  // The joints strictly between `ancestor` and `joint`, top-down; empty unless ancestry holds.
  [[nodiscard]] std::vector<int> pathBetween(int ancestor, int joint) const;

private:
  const Skeleton* skeleton_;
  std::vector<std::vector<int>> children_;
  std::vector<glm::vec3> positions_;
  std::vector<bool> end_marker_;
};

} // namespace emotionize
