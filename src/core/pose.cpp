#include "core/pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace emotionize {

void localToModel(const Skeleton& skeleton, std::span<const Transform> local,
                  std::vector<Transform>& model) {
  model.resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    const int parent = skeleton.parents[i];
    model[i] = parent < 0 ? local[i] : model[parent] * local[i];
  }
}

Transform jointModel(const Skeleton& skeleton, std::span<const Transform> local, int joint) {
  std::vector<int> ancestry; // joint first, root last
  for (int j = joint; j >= 0; j = skeleton.parents[j]) {
    ancestry.push_back(j);
  }
  Transform model = local[ancestry.back()];
  for (auto it = ancestry.rbegin() + 1; it != ancestry.rend(); ++it) {
    model = model * local[*it];
  }
  return model;
}

std::span<const Transform> framePose(const Clip& clip, int frame) {
  return {clip.frames.data() + static_cast<size_t>(frame) * clip.jointCount(),
          static_cast<size_t>(clip.jointCount())};
}

std::vector<Transform> modelPose(const Clip& clip, int frame) {
  std::vector<Transform> model;
  localToModel(clip.skeleton, framePose(clip, frame), model);
  return model;
}

std::vector<glm::vec3> modelPositions(const Clip& clip) {
  std::vector<glm::vec3> positions;
  positions.reserve(clip.frames.size());
  std::vector<Transform> model;
  for (int k = 0; k < clip.frameCount(); ++k) {
    localToModel(clip.skeleton, framePose(clip, k), model);
    for (const Transform& t : model) {
      positions.push_back(t.translation);
    }
  }
  return positions;
}

float restPoseExtent(const Skeleton& skeleton) {
  std::vector<Transform> model;
  localToModel(skeleton, skeleton.rest, model);
  glm::vec3 low(std::numeric_limits<float>::max());
  glm::vec3 high(std::numeric_limits<float>::lowest());
  for (const Transform& t : model) {
    low = glm::min(low, t.translation);
    high = glm::max(high, t.translation);
  }
  const glm::vec3 extent = high - low;
  return std::max({extent.x, extent.y, extent.z});
}

void sampleLocalPose(const Clip& clip, double frame, std::vector<Transform>& out) {
  out.resize(clip.jointCount());
  sampleLocalPose(clip, frame, std::span<Transform>(out));
}

void sampleLocalPose(const Clip& clip, double frame, std::span<Transform> out) {
  const int last = clip.frameCount() - 1;
  const double clamped = std::clamp(frame, 0.0, static_cast<double>(last));
  const int k0 = std::min(static_cast<int>(std::floor(clamped)), last);
  const int k1 = std::min(k0 + 1, last);
  const auto t = static_cast<float>(clamped - k0);
  const std::span<const Transform> a = framePose(clip, k0);
  if (t == 0.0F) {
    std::copy(a.begin(), a.end(), out.begin());
    return;
  }
  const std::span<const Transform> b = framePose(clip, k1);
  for (size_t j = 0; j < a.size(); ++j) {
    out[j] = interpolate(a[j], b[j], t);
  }
}

} // namespace emotionize
