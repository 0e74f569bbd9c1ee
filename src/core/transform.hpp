#pragma once
// Rigid transform with scale, the unit of every joint pose in emotionize.
//
// Space: a Transform maps points of a child's space into its parent's space:
//   p_parent = translation + rotation * (scale * p_child).
// Units: metres, unit quaternions. Axes: right-handed, +Y up (glTF's convention).
// Quaternion storage follows GLM: glm::quat(w, x, y, z). glTF and most files store
// [x, y, z, w]; convert only through quatFromXyzw / quatToXyzw below.

#include <array>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace emotionize {

struct Transform {
  glm::vec3 translation{0.0F};
  glm::quat rotation{1.0F, 0.0F, 0.0F, 0.0F};
  glm::vec3 scale{1.0F};

  // parent * child: the child's transform expressed in the parent's parent space.
  // Exact for uniform scale; non-uniform scale with rotated children is approximated the way
  // glTF and ozz do (scale is not sheared).
  [[nodiscard]] Transform operator*(const Transform& child) const;
  [[nodiscard]] glm::vec3 apply(const glm::vec3& point) const;
  [[nodiscard]] glm::mat4 matrix() const;
};

// Inline: forward kinematics runs these per joint and frame, many times per clip.
inline Transform Transform::operator*(const Transform& child) const {
  Transform out;
  out.translation = apply(child.translation);
  out.rotation = glm::normalize(rotation * child.rotation);
  out.scale = scale * child.scale;
  return out;
}

inline glm::vec3 Transform::apply(const glm::vec3& point) const {
  return translation + rotation * (scale * point);
}

[[nodiscard]] glm::quat quatFromXyzw(const std::array<float, 4>& xyzw);
[[nodiscard]] std::array<float, 4> quatToXyzw(const glm::quat& q);

// q or -q, whichever lies in the same hemisphere as `reference` (dot >= 0), so that
// interpolation between consecutive samples takes the short way.
[[nodiscard]] inline glm::quat alignHemisphere(const glm::quat& q, const glm::quat& reference) {
  return glm::dot(q, reference) < 0.0F ? -q : q;
}

// Decomposes a TRS matrix (no shear). Rotation is normalized.
[[nodiscard]] Transform transformFromMatrix(const glm::mat4& m);

// Interpolation between two poses: lerp for translation and scale, shortest-arc slerp for
// rotation. Inline: resampling runs it per joint and frame.
[[nodiscard]] inline Transform interpolate(const Transform& a, const Transform& b, float t) {
  Transform out;
  out.translation = glm::mix(a.translation, b.translation, t);
  out.scale = glm::mix(a.scale, b.scale, t);
  out.rotation = glm::normalize(glm::slerp(a.rotation, alignHemisphere(b.rotation, a.rotation), t));
  return out;
}

// Angle in radians of the rotation between two unit quaternions, in [0, pi]; accurate down to
// float rounding of the quaternions themselves (0 for equal ones).
[[nodiscard]] float angleBetween(const glm::quat& a, const glm::quat& b);

} // namespace emotionize
