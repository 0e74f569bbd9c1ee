#include "pipeline/upright.hpp"

#include <cmath>
#include <optional>
#include <string>

#include <glm/gtx/quaternion.hpp>

#include "mapping/character_frame.hpp"

namespace emotionize {
namespace {

// The signed coordinate axis nearest to `v`, ignoring the axis `skip` (-1 = none).
glm::vec3 nearestAxis(const glm::vec3& v, int skip = -1) {
  int best = -1;
  for (int axis = 0; axis < 3; ++axis) {
    if (axis != skip && (best < 0 || std::abs(v[axis]) > std::abs(v[best]))) {
      best = axis;
    }
  }
  glm::vec3 out(0.0F);
  out[best] = v[best] < 0.0F ? -1.0F : 1.0F;
  return out;
}

int axisIndex(const glm::vec3& unitAxis) {
  return unitAxis.x != 0.0F ? 0 : unitAxis.y != 0.0F ? 1 : 2;
}

std::string axisName(const glm::vec3& unitAxis) {
  const int axis = axisIndex(unitAxis);
  return std::string(unitAxis[axis] < 0.0F ? "-" : "+") + "xyz"[axis];
}

// The rotation taking up to +Y and forward to +Z (right = cross(forward, up) to -X).
glm::quat turnTo(const glm::vec3& up, const glm::vec3& forward) {
  const glm::vec3 right = glm::cross(forward, up);
  const glm::mat3 from(right, up, forward); // columns
  const glm::mat3 to(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
  return glm::normalize(glm::quat_cast(to * glm::transpose(from)));
}

void turnRoots(Clip& clip, const glm::quat& rotation) {
  const auto turn = [&](Transform& t) {
    t.translation = rotation * t.translation;
    t.rotation = glm::normalize(rotation * t.rotation);
  };
  for (int joint = 0; joint < clip.jointCount(); ++joint) {
    if (clip.skeleton.parents[joint] >= 0) {
      continue;
    }
    turn(clip.skeleton.rest[joint]);
    for (int k = 0; k < clip.frameCount(); ++k) {
      turn(clip.local(k, joint));
    }
  }
}

} // namespace

nlohmann::ordered_json turnUpright(MotionFile& file, UpAxis up, const MappingOverrides& overrides) {
  nlohmann::ordered_json report = nlohmann::ordered_json::object();
  std::optional<glm::vec3> upAxis;
  std::optional<glm::vec3> forward;
  if (up == UpAxis::y) {
    upAxis = glm::vec3(0, 1, 0);
  }
  if (up != UpAxis::y && !file.clips.empty()) {
    const Result<HumanoidMapping> mapping = mapHumanoid(file.clips.front(), overrides);
    std::optional<BodyAxes> axes;
    if (mapping) {
      // The pose the animation shows: its first frame when that is a standing pose (a file may
      // keep a Y-up rest pose and lay the character down by the root's rotation), else the
      // pose the mapping measured its frame in.
      const RigView first = RigView::firstFrame(file.clips.front());
      axes = humanoidShapeProblem(first, mapping->roles) ? std::nullopt
                                                         : bodyAxes(first, mapping->roles);
      if (!axes) {
        axes = BodyAxes{mapping->frame.up, mapping->frame.forward, mapping->frame.right,
                        mapping->frame.forward_guessed};
      }
    }
    upAxis = up == UpAxis::z ? std::optional(glm::vec3(0, 0, 1))
             : axes          ? std::optional(nearestAxis(axes->up))
                             : std::nullopt;
    if (upAxis && axes && !axes->forward_guessed) {
      forward = nearestAxis(axes->forward, axisIndex(*upAxis));
    }
  }
  report["up"] = upAxis ? nlohmann::ordered_json(axisName(*upAxis)) : nullptr;
  report["forward"] = forward ? nlohmann::ordered_json(axisName(*forward)) : nullptr;
  report["how"] = up == UpAxis::detect ? "detected" : up == UpAxis::y ? "--up y" : "--up z";
  glm::quat rotation(1.0F, 0.0F, 0.0F, 0.0F);
  const bool turned = upAxis && upAxis->y != 1.0F;
  if (turned) {
    rotation = forward ? turnTo(*upAxis, *forward)
                       : glm::normalize(glm::rotation(*upAxis, glm::vec3(0, 1, 0)));
    for (Clip& clip : file.clips) {
      turnRoots(clip, rotation);
    }
    file.notes.push_back("up axis " + axisName(*upAxis) + " turned to +y" +
                         (forward ? ", facing " + axisName(*forward) + " to +z" : ""));
  }
  report["turned"] = turned;
  const std::array<float, 4> xyzw = quatToXyzw(rotation);
  report["rotation_xyzw"] = {xyzw[0], xyzw[1], xyzw[2], xyzw[3]};
  return report;
}

} // namespace emotionize
