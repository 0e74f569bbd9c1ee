#include "quality/loop.hpp"

#include <algorithm>
#include <vector>

#include "core/pose.hpp"
#include "modify/foot_drift.hpp"

namespace emotionize {
namespace {

// Model-space positions of every mapped role's joint at one frame, relative to the hips'
// horizontal position (unmapped roles: unused).
std::vector<glm::vec3> rolePositions(const Clip& clip, const HumanoidMapping& mapping, int frame,
                                     const glm::vec3& up) {
  const std::vector<Transform> model = modelPose(clip, frame);
  const glm::vec3 hips = model[mapping.joint(Role::hips)].translation;
  const glm::vec3 origin = hips - glm::dot(hips, up) * up;
  std::vector<glm::vec3> out(kRoleCount, glm::vec3(0.0F));
  for (int r = 0; r < kRoleCount; ++r) {
    const int joint = mapping.roles[r].joint;
    if (joint >= 0 && joint < clip.jointCount()) {
      out[r] = model[joint].translation - origin;
    }
  }
  return out;
}

struct PoseDistance {
  double distance = 0.0;
  Role role = Role::hips;
};

// Largest distance of a mapped joint between poses a and b.
PoseDistance poseDistance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b,
                          const HumanoidMapping& mapping, const Clip& clip) {
  PoseDistance out;
  for (int r = 0; r < kRoleCount; ++r) {
    const int joint = mapping.roles[r].joint;
    if (joint < 0 || joint >= clip.jointCount()) {
      continue;
    }
    const double d = glm::distance(a[r], b[r]);
    if (d > out.distance) {
      out = {d, static_cast<Role>(r)};
    }
  }
  return out;
}

} // namespace

LoopSeam measureLoopSeam(const Clip& clip, const HumanoidMapping& mapping) {
  LoopSeam seam;
  const int last = clip.frameCount() - 1;
  seam.end_time_s = clip.timeOf(std::max(last, 0));
  if (last < 2 || !mapping.has(Role::hips) || mapping.joint(Role::hips) >= clip.jointCount()) {
    return seam;
  }
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  const std::vector<glm::vec3> first = rolePositions(clip, mapping, 0, up);
  const std::vector<glm::vec3> end = rolePositions(clip, mapping, last, up);
  const std::vector<glm::vec3> beforeEnd = rolePositions(clip, mapping, last - 1, up);
  std::vector<glm::vec3> next(end.size());
  for (size_t r = 0; r < end.size(); ++r) {
    next[r] = 2.0F * end[r] - beforeEnd[r];
  }
  const PoseDistance closed = poseDistance(first, end, mapping, clip);
  const PoseDistance open = poseDistance(first, next, mapping, clip);
  seam.open = open.distance < closed.distance;
  const PoseDistance& smaller = seam.open ? open : closed;
  seam.seam_m = smaller.distance;
  seam.worst_role = smaller.role;
  seam.loops = seam.seam_m <= kLoopTolerance * mapping.frame.height_m;
  return seam;
}

} // namespace emotionize
