#include "modify/foot_drift.hpp"

#include <algorithm>
#include <cmath>

#include "core/pose.hpp"

namespace emotionize {

float horizontalDrift(std::span<const glm::vec3> positions, const glm::vec3& up) {
  float drift = 0.0F;
  for (const glm::vec3& p : positions) {
    const glm::vec3 offset = p - positions.front();
    drift = std::max(drift, glm::length(offset - glm::dot(offset, up) * up));
  }
  return drift;
}

std::vector<glm::vec3> jointTrack(const Clip& clip, int joint, int first, int last) {
  const int begin = std::max(first, 0);
  const int end = std::min(last, clip.frameCount() - 1);
  std::vector<glm::vec3> track;
  track.reserve(static_cast<size_t>(std::max(0, end - begin + 1)));
  for (int k = begin; k <= end; ++k) {
    track.push_back(jointModel(clip.skeleton, framePose(clip, k), joint).translation);
  }
  return track;
}

} // namespace emotionize
