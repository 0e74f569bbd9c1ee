#include "core/clip.hpp"

#include <cmath>

namespace emotionize {

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

void Clip::resizeFrames(int frameCount) {
  frames.clear();
  frames.reserve(static_cast<size_t>(frameCount) * jointCount());
  for (int k = 0; k < frameCount; ++k) {
    frames.insert(frames.end(), skeleton.rest.begin(), skeleton.rest.end());
  }
}

void Clip::makeHemisphereContinuous() {
  for (int k = 1; k < frameCount(); ++k) {
    for (int j = 0; j < jointCount(); ++j) {
      local(k, j).rotation = alignHemisphere(local(k, j).rotation, local(k - 1, j).rotation);
    }
  }
}

void Clip::makeHemisphereContinuous(std::span<const int> joints) {
  for (int k = 1; k < frameCount(); ++k) {
    for (const int j : joints) {
      if (j >= 0) {
        local(k, j).rotation = alignHemisphere(local(k, j).rotation, local(k - 1, j).rotation);
      }
    }
  }
}

std::optional<std::string> Clip::validate() const {
  if (auto problem = skeleton.validate()) {
    return problem;
  }
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    return "fps is " + std::to_string(fps) + ", expected a positive finite number";
  }
  if (!std::isfinite(start_time_s)) {
    return "start time is not finite";
  }
  if (jointCount() == 0) {
    return "clip has no joints";
  }
  if (frames.size() % jointCount() != 0 || frames.empty()) {
    return "clip has " + std::to_string(frames.size()) +
           " local transforms, expected a positive multiple of " + std::to_string(jointCount()) +
           " joints";
  }
  for (int k = 0; k < frameCount(); ++k) {
    for (int j = 0; j < jointCount(); ++j) {
      const Transform& t = local(k, j);
      // Built only on failure: validate() runs on every clip, per frame and joint.
      const auto at = [&] {
        return "frame " + std::to_string(k) + ", joint '" + skeleton.names[j] + "'";
      };
      const float norm = glm::length(t.rotation);
      if (!finite(t.translation) || !finite(t.scale) || !std::isfinite(norm)) {
        return at() + ": value is not finite";
      }
      if (std::abs(norm - 1.0F) > 1e-3F) {
        return at() + ": rotation is not a unit quaternion (length " + std::to_string(norm) + ")";
      }
      if (k > 0 && glm::dot(t.rotation, local(k - 1, j).rotation) < 0.0F) {
        return at() + ": rotation flips hemisphere from the previous frame";
      }
    }
  }
  return std::nullopt;
}

} // namespace emotionize
