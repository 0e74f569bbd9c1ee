#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"

namespace emotionize {
namespace {

// Two branches off a rotated, scaled root, so a joint's model transform depends on its
// ancestors only and a wrong order or a sibling mixed in shows.
Skeleton branchedSkeleton() {
  Skeleton skeleton;
  const glm::quat turn = glm::angleAxis(0.7F, glm::normalize(glm::vec3{0.2F, 1.0F, 0.3F}));
  skeleton.add("root", -1, Transform{{0.1F, 0.9F, -0.2F}, turn, glm::vec3{1.5F}});
  skeleton.add("left", 0, Transform{{0.3F, 0.0F, 0.0F}, glm::conjugate(turn)});
  skeleton.add("right", 0, Transform{{-0.3F, 0.1F, 0.0F}, turn});
  skeleton.add("left_tip", 1, Transform{{0.0F, -0.4F, 0.2F}, turn * turn});
  skeleton.add("right_tip", 2, Transform{{0.0F, -0.5F, 0.0F}});
  return skeleton;
}

TEST(Pose, JointModelEqualsTheWholeSkeletonPassExactly) {
  const Skeleton skeleton = branchedSkeleton();
  std::vector<Transform> model;
  localToModel(skeleton, skeleton.rest, model);
  for (int j = 0; j < skeleton.size(); ++j) {
    const Transform one = jointModel(skeleton, skeleton.rest, j);
    EXPECT_EQ(one.translation, model[j].translation) << skeleton.names[j];
    EXPECT_EQ(one.rotation, model[j].rotation) << skeleton.names[j];
    EXPECT_EQ(one.scale, model[j].scale) << skeleton.names[j];
  }
  // Not the identity: the test would pass vacuously otherwise.
  EXPECT_GT(glm::length(model[3].translation - skeleton.rest[3].translation), 0.1F);
}

} // namespace
} // namespace emotionize
