#include "modify/hinge.hpp"

#include <cmath>

namespace emotionize {

float hingeFlexion(const glm::vec3& upper, const glm::vec3& lower, const glm::vec3& end,
                   const glm::vec3& axis) {
  glm::vec3 upperBone = lower - upper;
  glm::vec3 lowerBone = end - lower;
  upperBone -= glm::dot(upperBone, axis) * axis;
  lowerBone -= glm::dot(lowerBone, axis) * axis;
  return std::atan2(glm::dot(glm::cross(upperBone, lowerBone), axis),
                    glm::dot(upperBone, lowerBone));
}

float hingeReach(const glm::vec3& upper, const glm::vec3& lower, const glm::vec3& end,
                 const glm::vec3& axis, float flexion) {
  const glm::vec3 upperBone = lower - upper;
  const glm::vec3 lowerBone = end - lower;
  const float along = glm::dot(upperBone + lowerBone, axis);
  const float upperRadius = glm::length(upperBone - glm::dot(upperBone, axis) * axis);
  const float lowerRadius = glm::length(lowerBone - glm::dot(lowerBone, axis) * axis);
  // The radii meet at pi - flexion: law of cosines in the plane, plus the offset along the axis.
  const float inPlane = upperRadius * upperRadius + lowerRadius * lowerRadius +
                        2.0F * upperRadius * lowerRadius * std::cos(flexion);
  return std::sqrt(along * along + std::max(0.0F, inPlane));
}

glm::vec3 hingeBendDirection(const glm::vec3& line, const glm::vec3& axis) {
  // Bending by a positive flexion turns the lower bone about the axis away from the line's
  // direction, so the lower joint leaves the line towards line x axis.
  const glm::vec3 side = glm::cross(line, axis);
  const float length = glm::length(side);
  return length > 1e-6F ? side / length : glm::vec3(0.0F);
}

} // namespace emotionize
