#include "core/clip.hpp"

#include <cmath>

namespace emotionize {

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// alignHemisphere in place, written only when it flips (rarely): a branch instead of a
// select the compiler would build from four-lane broadcasts.
void alignInPlace(glm::quat& q, const glm::quat& reference) {
  if (glm::dot(q, reference) < 0.0F) {
    q = -q;
  }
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
  // Frame-major, so frame k's joint j follows frame k - 1's at one stride back.
  const auto stride = static_cast<size_t>(jointCount());
  const size_t count = static_cast<size_t>(frameCount()) * stride;
  for (size_t i = stride; i < count; ++i) {
    alignInPlace(frames[i].rotation, frames[i - stride].rotation);
  }
}

void Clip::makeHemisphereContinuous(std::span<const int> joints) {
  const auto stride = static_cast<size_t>(jointCount());
  const size_t count = static_cast<size_t>(frameCount()) * stride;
  for (const int joint : joints) {
    if (joint < 0) {
      continue;
    }
    for (size_t i = stride + static_cast<size_t>(joint); i < count; i += stride) {
      alignInPlace(frames[i].rotation, frames[i - stride].rotation);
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
  // One cheap pass over every value; the message is built only for the first failing one.
  const auto stride = static_cast<size_t>(jointCount());
  const size_t count = static_cast<size_t>(frameCount()) * stride;
  for (size_t i = 0; i < count; ++i) {
    const Transform& t = frames[i];
    const float norm = glm::length(t.rotation);
    const bool flips = i >= stride && glm::dot(t.rotation, frames[i - stride].rotation) < 0.0F;
    if (finite(t.translation) && finite(t.scale) && std::isfinite(norm) &&
        !(std::abs(norm - 1.0F) > 1e-3F) && !flips) {
      continue;
    }
    const std::string at =
        "frame " + std::to_string(i / stride) + ", joint '" + skeleton.names[i % stride] + "'";
    if (!finite(t.translation) || !finite(t.scale) || !std::isfinite(norm)) {
      return at + ": value is not finite";
    }
    if (std::abs(norm - 1.0F) > 1e-3F) {
      return at + ": rotation is not a unit quaternion (length " + std::to_string(norm) + ")";
    }
    return at + ": rotation flips hemisphere from the previous frame";
  }
  return std::nullopt;
}

} // namespace emotionize
