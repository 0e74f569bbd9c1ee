#include "mapping/rig_view.hpp"

#include <algorithm>

#include "core/pose.hpp"
#include "mapping/name_normalizer.hpp"

namespace emotionize {

RigView::RigView(const Skeleton& skeleton, std::span<const Transform> localPose)
    : skeleton_(&skeleton), children_(static_cast<size_t>(skeleton.size())),
      end_marker_(static_cast<size_t>(skeleton.size()), false) {
  std::vector<Transform> model;
  localToModel(skeleton, localPose, model);
  positions_.reserve(model.size());
  for (const Transform& t : model) {
    positions_.push_back(t.translation);
  }
  for (int j = 0; j < skeleton.size(); ++j) {
    if (skeleton.parents[j] >= 0) {
      children_[skeleton.parents[j]].push_back(j);
    }
    end_marker_[j] = normalizeJointName(skeleton.names[j]).end_marker;
  }
}

RigView RigView::firstFrame(const Clip& clip) {
  if (clip.frameCount() == 0) {
    return restPose(clip.skeleton);
  }
  return {clip.skeleton, framePose(clip, 0)};
}

RigView RigView::restPose(const Skeleton& skeleton) {
  return {skeleton, skeleton.rest};
}

std::vector<int> RigView::jointChildren(int joint) const {
  std::vector<int> out;
  for (const int child : children_[joint]) {
    if (!end_marker_[child]) {
      out.push_back(child);
    }
  }
  return out;
}

bool RigView::isAncestorOrSelf(int ancestor, int joint) const {
  for (int j = joint; j >= 0; j = parent(j)) {
    if (j == ancestor) {
      return true;
    }
  }
  return false;
}

int RigView::root(int joint) const {
  int j = joint;
  while (parent(j) >= 0) {
    j = parent(j);
  }
  return j;
}

float RigView::reach(int from, int joint) const {
  // An explicit stack: a rig may be a chain thousands of joints deep.
  float best = 0.0F;
  std::vector<int> stack{joint};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    best = std::max(best, glm::distance(position(from), position(j)));
    stack.insert(stack.end(), children_[j].begin(), children_[j].end());
  }
  return best;
}

std::vector<int> RigView::subtree(int joint) const {
  std::vector<int> out;
  std::vector<int> stack{joint};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    out.push_back(j);
    stack.insert(stack.end(), children_[j].begin(), children_[j].end());
  }
  return out;
}

std::vector<int> RigView::pathBetween(int ancestor, int joint) const {
  std::vector<int> path;
  if (ancestor == joint || !isAncestorOrSelf(ancestor, joint)) {
    return path;
  }
  for (int j = parent(joint); j != ancestor; j = parent(j)) {
    path.push_back(j);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace emotionize
