// Angles between rotations, down to the smallest ones a clip at a high frame rate steps by.

#include <cmath>

#include <gtest/gtest.h>

#include "core/transform.hpp"

namespace emotionize {
namespace {

TEST(Transform, AngleBetweenEqualRotationsIsZero) {
  const glm::quat q = glm::normalize(glm::quat(0.3F, -0.5F, 0.7F, 0.4F));
  EXPECT_EQ(angleBetween(q, q), 0.0F);
  EXPECT_EQ(angleBetween(q, -q), 0.0F); // the same rotation
}

TEST(Transform, AngleBetweenIsAccurateForSmallAndLargeAngles) {
  const glm::quat base = glm::normalize(glm::quat(0.9F, 0.1F, -0.3F, 0.2F));
  const glm::vec3 axis = glm::normalize(glm::vec3(0.2F, 1.0F, -0.4F));
  for (const float angle : {1e-4F, 1e-3F, 0.01F, 0.5F, 2.0F, 3.1F}) {
    const glm::quat turned = base * glm::angleAxis(angle, axis);
    // acos(|dot|) was off by up to 7e-4 rad here (0.04 degrees) for the small angles.
    EXPECT_NEAR(angleBetween(base, turned), angle, 2e-6F + 1e-5F * angle) << angle;
    EXPECT_NEAR(angleBetween(turned, base), angle, 2e-6F + 1e-5F * angle) << angle;
  }
}

} // namespace
} // namespace emotionize
