#include "quality/loop.hpp"

#include <algorithm>
#include <vector>

#include "core/pose.hpp"
#include "modify/foot_drift.hpp"

namespace emotionize {
namespace {

// Model-space positions of every mapped role's joint at one frame (unmapped roles: unused).
std::vector<glm::vec3> rolePositions(const Clip& clip, const HumanoidMapping& mapping, int frame) {
  const std::vector<Transform> model = modelPose(clip, frame);
  std::vector<glm::vec3> out(kRoleCount, glm::vec3(0.0F));
  for (int r = 0; r < kRoleCount; ++r) {
    const int joint = mapping.roles[r].joint;
    if (joint >= 0 && joint < clip.jointCount()) {
      out[r] = model[joint].translation;
    }
  }
  return out;
}

struct PoseDistance {
  double distance = 0.0;
  Role role = Role::hips;
};

// Largest distance of a mapped joint between poses a and b, b moved back by the hips'
// horizontal travel from a to b.
PoseDistance poseDistance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b,
                          const HumanoidMapping& mapping, const Clip& clip, const glm::vec3& up) {
  const auto hips = static_cast<size_t>(Role::hips);
  const glm::vec3 travel = b[hips] - a[hips];
  const glm::vec3 horizontal = travel - glm::dot(travel, up) * up;
  PoseDistance out;
  for (int r = 0; r < kRoleCount; ++r) {
    const int joint = mapping.roles[r].joint;
    if (joint < 0 || joint >= clip.jointCount()) {
      continue;
    }
    const double d = glm::distance(a[r], b[r] - horizontal);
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
  if (last < 2 || !mapping.has(Role::hips)) {
    return seam;
  }
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  const std::vector<glm::vec3> first = rolePositions(clip, mapping, 0);
  const std::vector<glm::vec3> end = rolePositions(clip, mapping, last);
  const PoseDistance gap = poseDistance(first, end, mapping, clip, up);
  seam.seam_m = gap.distance;
  seam.worst_role = gap.role;
  seam.end_step_m = std::max(
      poseDistance(first, rolePositions(clip, mapping, 1), mapping, clip, up).distance,
      poseDistance(rolePositions(clip, mapping, last - 1), end, mapping, clip, up).distance);
  seam.loops =
      seam.seam_m <= kLoopStepAllowance * seam.end_step_m + kLoopTolerance * mapping.frame.height_m;
  return seam;
}

} // namespace emotionize
