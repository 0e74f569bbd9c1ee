#include "core/transform.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec4(translation, 1.0F);
  return m;
}

glm::quat quatFromXyzw(const std::array<float, 4>& xyzw) {
  return {xyzw[3], xyzw[0], xyzw[1], xyzw[2]};
}

std::array<float, 4> quatToXyzw(const glm::quat& q) {
  return {q.x, q.y, q.z, q.w};
}

Transform transformFromMatrix(const glm::mat4& m) {
  Transform out;
  out.translation = glm::vec3(m[3]);
  glm::vec3 axes[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  out.scale = {glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2])};
  // A mirroring matrix has a negative determinant: put the sign on one scale axis.
  if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0.0F) {
    out.scale.x = -out.scale.x;
  }
  glm::mat3 rotation;
  for (int i = 0; i < 3; ++i) {
    rotation[i] = out.scale[i] != 0.0F ? axes[i] / out.scale[i] : glm::vec3(0.0F);
  }
  out.rotation = glm::normalize(glm::quat_cast(rotation));
  return out;
}

float angleBetween(const glm::quat& a, const glm::quat& b) {
  // From the chord between the quaternions (b taken into a's hemisphere) rather than
  // acos(|dot|): near 0 the dot rounds to a float step below 1, and acos of that is already
  // 0.04 degrees. The chord is at most sqrt(2) there, so asin stays well-conditioned.
  const glm::quat c = alignHemisphere(b, a);
  const glm::vec4 chord(a.x - c.x, a.y - c.y, a.z - c.z, a.w - c.w);
  return 4.0F * std::asin(std::min(1.0F, 0.5F * glm::length(chord)));
}

} // namespace emotionize
