#include "emotion/body_frame.hpp"

#include <cmath>

#include "core/pose.hpp"
#include "mapping/vertical_axis.hpp"

namespace emotionize {

glm::quat modelRotation(const Clip& clip, int frame, int joint) {
  glm::quat rotation{1.0F, 0.0F, 0.0F, 0.0F};
  for (int j = joint; j >= 0; j = clip.skeleton.parents[j]) {
    rotation = clip.local(frame, j).rotation * rotation;
  }
  return glm::normalize(rotation);
}

glm::quat twistAbout(const glm::quat& q, const glm::vec3& axis) {
  const glm::vec3 v(q.x, q.y, q.z);
  const glm::vec3 along = glm::dot(v, axis) * axis;
  const glm::quat twist(q.w, along.x, along.y, along.z);
  const float length = glm::length(twist);
  // A half-turn swing leaves no twist to speak of: keep the heading.
  return length < 1e-6F ? glm::quat(1.0F, 0.0F, 0.0F, 0.0F) : twist / length;
}

namespace {

// The mapping's frame stood upright: the axes at frame 0.
FrameAxes uprightAxes(const CharacterFrame& frame) {
  const glm::vec3 up = verticalAxis(frame.up);
  const glm::vec3 level = frame.forward - glm::dot(frame.forward, up) * up;
  if (glm::length(level) < 1e-6F) {
    return {frame.right, frame.up, frame.forward}; // no facing to level: the frame as measured
  }
  const glm::vec3 forward = glm::normalize(level);
  return {glm::cross(forward, up), up, forward};
}

} // namespace

std::vector<FrameAxes> characterAxesOverTime(const Clip& clip, const HumanoidMapping& mapping) {
  const FrameAxes start = uprightAxes(mapping.frame);
  std::vector<FrameAxes> axes(static_cast<size_t>(clip.frameCount()), start);
  const int hips = mapping.joint(Role::hips);
  if (hips < 0 || hips >= clip.jointCount() || clip.frameCount() == 0) {
    return axes;
  }
  const glm::quat first = modelRotation(clip, 0, hips);
  for (int k = 0; k < clip.frameCount(); ++k) {
    const glm::quat turn = twistAbout(modelRotation(clip, k, hips) * glm::inverse(first), start.up);
    axes[k] = {turn * start.right, start.up, turn * start.forward};
  }
  return axes;
}

glm::dvec2 tiltDeg(const glm::vec3& direction, const FrameAxes& axes) {
  const double up = glm::dot(direction, axes.up);
  return {glm::degrees(std::atan2(glm::dot(direction, axes.forward), up)),
          glm::degrees(std::atan2(glm::dot(direction, axes.right), up))};
}

glm::vec3 headAxisLocal(const Clip& clip, int head) {
  for (const int child : clip.skeleton.children(head)) {
    const glm::vec3 offset = clip.skeleton.rest[child].translation;
    if (glm::length(offset) > 1e-6F) {
      return offset;
    }
  }
  std::vector<Transform> rest;
  localToModel(clip.skeleton, clip.skeleton.rest, rest);
  const int parent = clip.skeleton.parents[head];
  const glm::vec3 bone =
      parent >= 0 ? rest[head].translation - rest[parent].translation : glm::vec3(0, 1, 0);
  return glm::inverse(rest[head].rotation) * bone;
}

} // namespace emotionize
