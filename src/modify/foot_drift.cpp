#include "modify/foot_drift.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {

float horizontalDrift(std::span<const glm::vec3> positions, const glm::vec3& up) {
  float drift = 0.0F;
  for (const glm::vec3& p : positions) {
    const glm::vec3 offset = p - positions.front();
    drift = std::max(drift, glm::length(offset - glm::dot(offset, up) * up));
  }
  return drift;
}

glm::vec3 verticalAxis(const glm::vec3& characterUp) {
  int axis = 1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(characterUp[i]) > std::abs(characterUp[axis])) {
      axis = i;
    }
  }
  glm::vec3 vertical{0.0F};
  vertical[axis] = characterUp[axis] < 0.0F ? -1.0F : 1.0F;
  return vertical;
}

std::vector<glm::vec3> jointTrack(const Clip& clip, int joint, int first, int last) {
  // Only the joint's ancestors matter: composing root to joint in the order localToModel uses
  // gives the same floats at a fraction of a whole-skeleton pass per frame.
  std::vector<int> chain;
  for (int j = joint; j >= 0; j = clip.skeleton.parents[j]) {
    chain.push_back(j);
  }
  std::reverse(chain.begin(), chain.end());
  const int begin = std::max(first, 0);
  const int end = std::min(last, clip.frameCount() - 1);
  std::vector<glm::vec3> track;
  track.reserve(static_cast<size_t>(std::max(0, end - begin + 1)));
  for (int k = begin; k <= end; ++k) {
    Transform model = clip.local(k, chain.front());
    for (size_t i = 1; i < chain.size(); ++i) {
      model = model * clip.local(k, chain[i]);
    }
    track.push_back(model.translation);
  }
  return track;
}

} // namespace emotionize
