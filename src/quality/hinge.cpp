#include "quality/hinge.hpp"

#include <cmath>

namespace emotionize {
namespace {

struct HingeRoles {
  Role upper, lower, end;
  Side side;
  bool knee;
};
constexpr HingeRoles kHinges[] = {
    {Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot, Side::left, true},
    {Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot, Side::right, true},
    {Role::leftUpperArm, Role::leftLowerArm, Role::leftHand, Side::left, false},
    {Role::rightUpperArm, Role::rightLowerArm, Role::rightHand, Side::right, false},
};

// Below this mean |cross(u, l)| the source's own bend does not define the axis.
const double kMinMeanBend = std::sin(5.0 * 3.14159265358979323846 / 180.0);
// hingeDirection's limit: |cross(axis, line)| below sin 17 deg.
constexpr float kMinAxisToLine = 0.3F;

struct Bones {
  glm::vec3 upper; // unit
  glm::vec3 lower; // unit
};

std::optional<Bones> bonesAt(const Hinge& hinge, const ModelFrames& frames, int frame) {
  const glm::vec3 u = frames.position(frame, hinge.lower) - frames.position(frame, hinge.upper);
  const glm::vec3 l = frames.position(frame, hinge.end) - frames.position(frame, hinge.lower);
  if (glm::length(u) < 1e-6F || glm::length(l) < 1e-6F) {
    return std::nullopt;
  }
  return Bones{glm::normalize(u), glm::normalize(l)};
}

glm::vec3 axisWorld(const Hinge& hinge, const ModelFrames& frames, int frame) {
  return frames.at(frame, hinge.lower).rotation * hinge.axis_local;
}

} // namespace

std::vector<Hinge> sourceHinges(const HumanoidMapping& mapping, const ModelFrames& source) {
  std::vector<Hinge> hinges;
  for (const HingeRoles& roles : kHinges) {
    Hinge hinge{roles.lower, roles.side, mapping.joint(roles.upper), mapping.joint(roles.lower),
                mapping.joint(roles.end)};
    if (hinge.upper < 0 || hinge.lower < 0 || hinge.end < 0 || source.frameCount() == 0) {
      continue;
    }
    glm::dvec3 sum(0.0);
    for (int k = 0; k < source.frameCount(); ++k) {
      if (const auto bones = bonesAt(hinge, source, k)) {
        const glm::quat toLocal = glm::inverse(source.at(k, hinge.lower).rotation);
        sum += glm::dvec3(toLocal * glm::cross(bones->upper, bones->lower));
      }
    }
    if (glm::length(sum) / source.frameCount() >= kMinMeanBend) {
      hinge.axis_local = glm::vec3(glm::normalize(sum));
    } else {
      const glm::vec3 anatomical = roles.knee ? -mapping.frame.right : mapping.frame.right;
      hinge.axis_local = glm::inverse(source.at(0, hinge.lower).rotation) * anatomical;
    }
    hinges.push_back(hinge);
  }
  return hinges;
}

double signedFlexionDeg(const Hinge& hinge, const ModelFrames& frames, int frame) {
  const auto bones = bonesAt(hinge, frames, frame);
  if (!bones) {
    return 0.0;
  }
  const glm::vec3 bend = glm::cross(bones->upper, bones->lower);
  return glm::degrees(
      std::atan2(static_cast<double>(glm::dot(bend, axisWorld(hinge, frames, frame))),
                 static_cast<double>(glm::dot(bones->upper, bones->lower))));
}

std::optional<glm::vec3> hingeDirection(const Hinge& hinge, const ModelFrames& frames, int frame) {
  const glm::vec3 line = frames.position(frame, hinge.end) - frames.position(frame, hinge.upper);
  if (glm::length(line) < 1e-6F) {
    return std::nullopt;
  }
  const glm::vec3 direction = glm::cross(glm::normalize(line), axisWorld(hinge, frames, frame));
  if (glm::length(direction) < kMinAxisToLine) {
    return std::nullopt;
  }
  return glm::normalize(direction);
}

} // namespace emotionize
