#include "mapping/character_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mapping/limb_roles.hpp"

namespace emotionize {
namespace {

constexpr float kMaxSpineAngleDeg = 60.0F;
// A head subtree reaching less than this fraction of the height above the head joint has no
// crown joint; the head joint is then taken to sit at kHeadJointFraction of the stature.
constexpr float kCrownMissing = 0.03F;
constexpr float kHeadJointFraction = 0.9F;
// Hands lower than this fraction of the leg length above the feet count as on the ground.
constexpr float kGroundedHandFraction = 0.15F;

int jointOf(const RoleAssignments& roles, Role role) {
  return roles[static_cast<int>(role)].joint;
}

glm::vec3 perpendicular(const glm::vec3& v, const glm::vec3& unitAxis) {
  return v - unitAxis * glm::dot(v, unitAxis);
}

// The child of `joint` whose subtree reaches farthest, end markers included, or -1.
int farthestChild(const RigView& rig, int joint) {
  int best = -1;
  float bestReach = 0.0F;
  for (const int child : rig.children(joint)) {
    const float r = rig.reach(joint, child);
    if (r > bestReach) {
      best = child;
      bestReach = r;
    }
  }
  return best;
}

// Where a leg meets the ground: its toes, or its foot when it has none.
int soleOf(const RoleAssignments& roles, Limb leg) {
  const std::array<Role, 4> r = limbRoles(leg);
  return jointOf(roles, r[3]) >= 0 ? jointOf(roles, r[3]) : jointOf(roles, r[2]);
}

// Upper leg to sole along the chain.
float legLength(const RigView& rig, const RoleAssignments& roles, Limb leg) {
  const std::array<Role, 4> r = limbRoles(leg);
  float length = 0.0F;
  int previous = jointOf(roles, r[0]);
  for (size_t i = 1; i < r.size(); ++i) {
    if (const int joint = jointOf(roles, r[i]); joint >= 0) {
      length += glm::distance(rig.position(previous), rig.position(joint));
      previous = joint;
    }
  }
  return length;
}

std::string quoted(const RigView& rig, int joint) {
  return "'" + rig.skeleton().names[joint] + "'";
}

// Lowest or highest value of dot(position, axis) over a joint's subtree.
void extentAlong(const RigView& rig, int joint, const glm::vec3& axis, float& low, float& high) {
  for (const int j : rig.subtree(joint)) {
    const float v = glm::dot(rig.position(j), axis);
    low = std::min(low, v);
    high = std::max(high, v);
  }
}

} // namespace

std::optional<BodyAxes> bodyAxes(const RigView& rig, const RoleAssignments& roles) {
  const int head = jointOf(roles, Role::head);
  const int leftFoot = jointOf(roles, Role::leftFoot);
  const int rightFoot = jointOf(roles, Role::rightFoot);
  if (head < 0 || leftFoot < 0 || rightFoot < 0) {
    return std::nullopt;
  }
  const glm::vec3 feet = 0.5F * (rig.position(leftFoot) + rig.position(rightFoot));
  const glm::vec3 toHead = rig.position(head) - feet;
  const float bodyLength = glm::length(toHead);
  if (!(bodyLength > 0.0F)) {
    return std::nullopt;
  }
  BodyAxes axes;
  axes.up = toHead / bodyLength;
  const float eps = 1e-3F * bodyLength;

  glm::vec3 fromFeet{0.0F};
  for (const auto& [foot, toesRole] :
       {std::pair{leftFoot, Role::leftToes}, std::pair{rightFoot, Role::rightToes}}) {
    const int toes =
        jointOf(roles, toesRole) >= 0 ? jointOf(roles, toesRole) : farthestChild(rig, foot);
    if (toes >= 0) {
      const glm::vec3 v = perpendicular(rig.position(toes) - rig.position(foot), axes.up);
      if (glm::length(v) > eps) {
        fromFeet += glm::normalize(v);
      }
    }
  }
  // Knees point forward: each knee's offset from its hip-ankle line, relative to the leg length
  // (a knee bent by a tenth of the leg counts as much as a foot).
  glm::vec3 fromKnees{0.0F};
  for (const Limb leg : {Limb::leftLeg, Limb::rightLeg}) {
    const std::array<Role, 4> r = limbRoles(leg);
    if (jointOf(roles, r[0]) >= 0 && jointOf(roles, r[1]) >= 0) {
      const glm::vec3 hipToFoot =
          0.5F * (rig.position(jointOf(roles, r[0])) + rig.position(jointOf(roles, r[2])));
      const glm::vec3 bend = perpendicular(rig.position(jointOf(roles, r[1])) - hipToFoot, axes.up);
      fromKnees += 10.0F * bend / std::max(legLength(rig, roles, leg), eps);
    }
  }
  const glm::vec3 cues = fromFeet + fromKnees;
  if (glm::length(cues) > 0.1F) {
    axes.forward = glm::normalize(cues);
  } else {
    axes.forward_guessed = true;
    glm::vec3 guess = perpendicular(glm::vec3{0.0F, 0.0F, 1.0F}, axes.up);
    if (glm::length(guess) < 0.1F) {
      guess = perpendicular(glm::vec3{1.0F, 0.0F, 0.0F}, axes.up);
    }
    axes.forward = glm::normalize(guess);
  }
  axes.right = glm::cross(axes.forward, axes.up);
  return axes;
}

std::optional<std::string> humanoidShapeProblem(const RigView& rig, const RoleAssignments& roles) {
  const auto pos = [&](Role role) { return rig.position(jointOf(roles, role)); };
  const glm::vec3 feet = 0.5F * (rig.position(soleOf(roles, Limb::leftLeg)) +
                                 rig.position(soleOf(roles, Limb::rightLeg)));
  const glm::vec3 hipJoints = 0.5F * (pos(Role::leftUpperLeg) + pos(Role::rightUpperLeg));
  const glm::vec3 legs = hipJoints - feet;
  const glm::vec3 spine = pos(Role::head) - pos(Role::hips);
  if (glm::length(legs) <= 0.0F || glm::length(spine) <= 0.0F) {
    return "the legs or the spine have no length in this pose";
  }
  const glm::vec3 legsUp = glm::normalize(legs);
  const float cosine = std::clamp(glm::dot(legsUp, glm::normalize(spine)), -1.0F, 1.0F);
  const float angle = std::acos(cosine) * 180.0F / std::numbers::pi_v<float>;
  std::string problem;
  if (angle > kMaxSpineAngleDeg) {
    problem = "the spine (" + quoted(rig, jointOf(roles, Role::hips)) + " to " +
              quoted(rig, jointOf(roles, Role::head)) + ") is " +
              std::to_string(static_cast<int>(std::lround(angle))) +
              " degrees from the legs' direction, a standing humanoid's is under " +
              std::to_string(static_cast<int>(kMaxSpineAngleDeg));
  }
  const float legLen =
      0.5F * (legLength(rig, roles, Limb::leftLeg) + legLength(rig, roles, Limb::rightLeg));
  const float leftHand = glm::dot(pos(Role::leftHand) - feet, legsUp);
  const float rightHand = glm::dot(pos(Role::rightHand) - feet, legsUp);
  if (std::max(leftHand, rightHand) < kGroundedHandFraction * legLen) {
    problem += (problem.empty() ? "" : ", and ");
    problem += "both 'hands' (" + quoted(rig, jointOf(roles, Role::leftHand)) + ", " +
               quoted(rig, jointOf(roles, Role::rightHand)) +
               ") are down at the feet like the paws of a four-legged animal";
  }
  if (problem.empty()) {
    return std::nullopt;
  }
  return problem;
}

CharacterFrame measureFrame(const RigView& rig, const RoleAssignments& roles,
                            const BodyAxes& axes) {
  float headLow = std::numeric_limits<float>::max();
  float headHigh = std::numeric_limits<float>::lowest();
  extentAlong(rig, jointOf(roles, Role::head), axes.up, headLow, headHigh);
  float feetLow = std::numeric_limits<float>::max();
  float feetHigh = std::numeric_limits<float>::lowest();
  for (const Role role : {Role::leftFoot, Role::rightFoot, Role::leftToes, Role::rightToes}) {
    if (jointOf(roles, role) >= 0) {
      extentAlong(rig, jointOf(roles, role), axes.up, feetLow, feetHigh);
    }
  }
  CharacterFrame frame;
  frame.up = axes.up;
  frame.forward = axes.forward;
  frame.right = axes.right;
  frame.forward_guessed = axes.forward_guessed;
  const float headJoint = glm::dot(rig.position(jointOf(roles, Role::head)), axes.up);
  frame.height_m = headHigh - feetLow;
  // Without a joint above the head (BVH end sites at the head joint, glTF rigs whose head is a
  // leaf) the crown is estimated: a standing human's head joint sits at ~90% of the stature.
  if (headHigh - headJoint < kCrownMissing * frame.height_m) {
    frame.height_m = (headJoint - feetLow) / kHeadJointFraction;
  }
  return frame;
}

} // namespace emotionize
