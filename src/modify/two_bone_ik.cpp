#include "modify/two_bone_ik.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace emotionize {
namespace {

constexpr float kTiny = 1e-6F;
// A pole this far (times the shorter bone) from the upper->target line fixes the bend side
// fully; closer poles twist the chain proportionally less.
constexpr float kClearPoleFraction = 0.2F;

// A unit vector perpendicular to `v` (v non-zero).
glm::vec3 anyPerpendicular(const glm::vec3& v) {
  const glm::vec3 helper = std::abs(v.x) < 0.9F * glm::length(v) ? glm::vec3(1.0F, 0.0F, 0.0F)
                                                                 : glm::vec3(0.0F, 1.0F, 0.0F);
  return glm::normalize(glm::cross(v, helper));
}

// The part of `v` perpendicular to the unit vector `axis`.
glm::vec3 perpendicularPart(const glm::vec3& v, const glm::vec3& axis) {
  return v - glm::dot(v, axis) * axis;
}

// Signed angle from `from` to `to` about the unit `axis` (both perpendicular to it).
float signedAngle(const glm::vec3& from, const glm::vec3& to, const glm::vec3& axis) {
  return std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
}

// The hinge axis of the lower joint: the normal of the plane upper, lower, end; for a straight
// (or fully folded) chain, the normal of the plane through the pole, else any perpendicular.
glm::vec3 hingeAxis(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                    const glm::vec3& pole) {
  const glm::vec3 bend = glm::cross(a - b, c - b);
  if (glm::length(bend) > kTiny * glm::length(a - b) * glm::length(c - b)) {
    return glm::normalize(bend);
  }
  const glm::vec3 towardsPole = glm::cross(a - b, pole - b);
  if (glm::length(towardsPole) > kTiny * glm::length(a - b)) {
    return glm::normalize(towardsPole);
  }
  return anyPerpendicular(a - b);
}

// The turn of the lower joint about the rig's hinge `axis` (model space, through b) that
// brings the end to `distance` from a, as nearly as the axis allows, at a flexion within the
// hinge's range (bent the positive way). Nothing when the axis lies along a bone.
std::optional<glm::quat> foldAboutHinge(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                        const glm::vec3& axis, const HingeAxis& hinge,
                                        float distance) {
  const glm::vec3 toUpper = perpendicularPart(a - b, axis);
  const glm::vec3 toEnd = perpendicularPart(c - b, axis);
  const float upperRadius = glm::length(toUpper);
  const float endRadius = glm::length(toEnd);
  if (upperRadius < kTiny * glm::length(a - b) || endRadius < kTiny * glm::length(c - b)) {
    return std::nullopt;
  }
  // The fold keeps the offset of a and c along the axis and the two radii; only the angle
  // between the radii (pi minus the flexion) changes.
  const float along = glm::dot(c - a, axis);
  const float cosInterior =
      (along * along + upperRadius * upperRadius + endRadius * endRadius - distance * distance) /
      (2.0F * upperRadius * endRadius);
  const float wanted =
      std::clamp(glm::pi<float>() - std::acos(std::clamp(cosInterior, -1.0F, 1.0F)),
                 hinge.min_flexion_rad, hinge.max_flexion_rad);
  return glm::angleAxis(wanted - hingeFlexion(a, b, c, axis), axis);
}

// Only the bone upper->lower (or lower->end) has length: that bone aims at the target alone.
TwoBoneIkResult aimOneBone(const TwoBoneIkInput& in, bool aimUpper) {
  TwoBoneIkResult out;
  const glm::vec3 pivot = aimUpper ? in.upper.translation : in.lower.translation;
  const glm::quat swing = rotationBetween(in.end.translation - pivot, in.target - pivot);
  out.upper_model = aimUpper ? glm::normalize(swing * in.upper.rotation) : in.upper.rotation;
  out.lower_model = glm::normalize(swing * in.lower.rotation);
  const glm::quat lowerParent =
      aimUpper ? glm::normalize(swing * in.lower_parent.rotation) : in.lower_parent.rotation;
  out.upper_local = glm::normalize(glm::inverse(in.parent.rotation) * out.upper_model);
  out.lower_local = glm::normalize(glm::inverse(lowerParent) * out.lower_model);
  out.end_position = pivot + swing * (in.end.translation - pivot);
  return out;
}

} // namespace

glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to) {
  const float fromLength = glm::length(from);
  const float toLength = glm::length(to);
  if (fromLength < kTiny || toLength < kTiny) {
    return {1.0F, 0.0F, 0.0F, 0.0F};
  }
  const glm::vec3 f = from / fromLength;
  const glm::vec3 t = to / toLength;
  const float d = glm::dot(f, t);
  if (d < -1.0F + 1e-6F) {
    return glm::angleAxis(glm::pi<float>(), anyPerpendicular(f));
  }
  // Half-angle form: (1 + cos, sin * axis) normalized is the rotation by the angle between.
  const glm::vec3 axis = glm::cross(f, t);
  return glm::normalize(glm::quat(1.0F + d, axis.x, axis.y, axis.z));
}

TwoBoneIkResult solveTwoBoneIk(const TwoBoneIkInput& in) {
  const glm::vec3 a = in.upper.translation;
  const glm::vec3 b = in.lower.translation;
  const glm::vec3 c = in.end.translation;
  const float upperLength = glm::length(b - a);
  const float lowerLength = glm::length(c - b);

  TwoBoneIkResult out;
  if (upperLength < kTiny && lowerLength < kTiny) {
    out.upper_model = in.upper.rotation;
    out.lower_model = in.lower.rotation;
    out.upper_local = glm::normalize(glm::inverse(in.parent.rotation) * in.upper.rotation);
    out.lower_local = glm::normalize(glm::inverse(in.lower_parent.rotation) * in.lower.rotation);
    out.end_position = c;
  } else if (upperLength < kTiny || lowerLength < kTiny) {
    out = aimOneBone(in, lowerLength < kTiny);
  } else {
    // 1. Fold or unfold the lower joint about its hinge so |end - upper| is the target distance
    //    (clamped to what the bones can span and, with the rig's hinge, its flexion range).
    const float distance = std::clamp(
        glm::length(in.target - a), std::abs(upperLength - lowerLength), upperLength + lowerLength);
    const std::optional<glm::vec3> rigAxis =
        in.hinge ? std::optional(hingeAxisModel(*in.hinge, in.lower.rotation)) : std::nullopt;
    std::optional<glm::quat> rigFold;
    if (rigAxis) {
      rigFold = foldAboutHinge(a, b, c, *rigAxis, *in.hinge, distance);
    }
    glm::quat fold{1.0F, 0.0F, 0.0F, 0.0F};
    if (rigFold) {
      fold = *rigFold;
    } else {
      const glm::vec3 hinge = hingeAxis(a, b, c, in.pole);
      const float currentAngle = signedAngle(a - b, c - b, hinge);
      const float cosWanted =
          (upperLength * upperLength + lowerLength * lowerLength - distance * distance) /
          (2.0F * upperLength * lowerLength);
      const float wantedAngle = std::acos(std::clamp(cosWanted, -1.0F, 1.0F));
      fold = glm::angleAxis(wantedAngle - currentAngle, hinge);
    }
    const glm::vec3 folded = b + fold * (c - b);

    // 2. Swing the upper joint so the end points at the target.
    glm::vec3 aim = in.target - a;
    if (glm::length(aim) < kTiny) {
      aim = folded - a; // a target on the upper joint: any direction is as close; keep this one
    }
    const glm::quat swing = rotationBetween(folded - a, aim);

    // 3. Twist about the upper->target line so the knee lies on the pole's side. With the
    //    rig's hinge the chain's side is its bend direction, defined however straight it is.
    //    Without it the side is the knee point's, which says little when the chain is nearly
    //    straight, and so does a pole close to that line: the twist then fades out with the
    //    pole's distance from the line, so the chain never spins about itself.
    glm::quat twist{1.0F, 0.0F, 0.0F, 0.0F};
    if (glm::length(aim) >= kTiny) {
      const glm::vec3 line = glm::normalize(aim);
      const glm::vec3 knee = rigFold ? hingeBendDirection(line, swing * *rigAxis)
                                     : perpendicularPart(swing * (b - a), line);
      const glm::vec3 pole = perpendicularPart(in.pole - a, line);
      const float poleDistance = glm::length(pole);
      if (glm::length(knee) > kTiny && poleDistance > kTiny) {
        const float clearPole = kClearPoleFraction * std::min(upperLength, lowerLength);
        const float x = std::min(1.0F, poleDistance / clearPole);
        const float confidence = x * x * (3.0F - 2.0F * x);
        twist = glm::angleAxis(confidence * signedAngle(knee, pole, line), line);
      }
    }

    const glm::quat total = glm::normalize(twist * swing);
    out.upper_model = glm::normalize(total * in.upper.rotation);
    out.lower_model = glm::normalize(total * fold * in.lower.rotation);
    const glm::quat lowerParent = glm::normalize(total * in.lower_parent.rotation);
    out.upper_local = glm::normalize(glm::inverse(in.parent.rotation) * out.upper_model);
    out.lower_local = glm::normalize(glm::inverse(lowerParent) * out.lower_model);
    out.end_position = a + total * (folded - a);
  }
  out.reach_error_m = glm::length(out.end_position - in.target);
  out.reached = out.reach_error_m <= kTwoBoneIkTolerance_m;
  return out;
}

} // namespace emotionize
