#include "segment/effector_signals.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/pose.hpp"

namespace emotionize {
namespace {

// The joint pair whose connecting line gives the body's heading: the thighs, else the upper
// arms; {-1, -1} when neither pair is mapped.
std::pair<int, int> headingPair(const HumanoidMapping& mapping) {
  if (mapping.has(Role::leftUpperLeg) && mapping.has(Role::rightUpperLeg)) {
    return {mapping.joint(Role::leftUpperLeg), mapping.joint(Role::rightUpperLeg)};
  }
  if (mapping.has(Role::leftUpperArm) && mapping.has(Role::rightUpperArm)) {
    return {mapping.joint(Role::leftUpperArm), mapping.joint(Role::rightUpperArm)};
  }
  return {-1, -1};
}

// Angle (radians, about `up`) that turns the body's lateral line at `frame` back onto the
// character frame's right axis.
float headingCorrection(const ModelTracks& tracks, const CharacterFrame& frame,
                        std::pair<int, int> pair, int k) {
  if (pair.first < 0) {
    return 0.0F;
  }
  // Right minus left points along the character frame's right axis when facing forward.
  const glm::vec3 lateral = tracks.at(k, pair.second) - tracks.at(k, pair.first);
  const float x = glm::dot(lateral, frame.right);
  const float z = glm::dot(lateral, frame.forward);
  if (x * x + z * z < 1e-12F) {
    return 0.0F;
  }
  return -std::atan2(z, x);
}

// The upper end of the body centre's line: the neck, else the head, else the chest; or -1.
int upperBodyJoint(const HumanoidMapping& mapping) {
  for (const Role role : {Role::neck, Role::head, Role::upperChest, Role::chest}) {
    if (mapping.has(role)) {
      return mapping.joint(role);
    }
  }
  return -1;
}

} // namespace

glm::vec3 ModelTracks::at(int frame, int joint) const {
  const int column = joints.column(joint);
  if (column < 0) {
    throw std::logic_error("joint " + std::to_string(joint) + " is not among the tracked joints");
  }
  return positions[static_cast<size_t>(frame) * joints.joints().size() + column];
}

std::vector<glm::vec3> ModelTracks::track(int joint) const {
  std::vector<glm::vec3> out;
  out.reserve(static_cast<size_t>(frame_count));
  for (int k = 0; k < frame_count; ++k) {
    out.push_back(at(k, joint));
  }
  return out;
}

ModelTracks computeModelTracks(const Clip& clip, std::span<const int> joints) {
  JointSubset subset(clip.skeleton, joints);
  std::vector<glm::vec3> positions = modelPositions(clip, subset);
  return {std::move(subset), clip.frameCount(), std::move(positions)};
}

std::vector<int> bodyTrackJoints(const HumanoidMapping& mapping, int joint) {
  const std::pair<int, int> pair = headingPair(mapping);
  return {joint, mapping.joint(Role::hips), pair.first, pair.second};
}

std::vector<int> bodyCentreJoints(const HumanoidMapping& mapping) {
  return bodyTrackJoints(mapping, upperBodyJoint(mapping));
}

std::vector<glm::vec3> bodyTrack(const ModelTracks& tracks, const HumanoidMapping& mapping,
                                 int joint) {
  const CharacterFrame& axes = mapping.frame;
  const int hips = mapping.joint(Role::hips);
  const std::pair<int, int> pair = headingPair(mapping);
  std::vector<glm::vec3> out;
  out.reserve(static_cast<size_t>(tracks.frame_count));
  for (int k = 0; k < tracks.frame_count; ++k) {
    const glm::vec3 relative =
        tracks.at(k, joint) - (hips >= 0 ? tracks.at(k, hips) : glm::vec3(0.0F));
    const float x = glm::dot(relative, axes.right);
    const float z = glm::dot(relative, axes.forward);
    const float angle = headingCorrection(tracks, axes, pair, k);
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    // Rotating (x, z) by `angle` in the right/forward plane.
    out.emplace_back(c * x - s * z, glm::dot(relative, axes.up), s * x + c * z);
  }
  return out;
}

std::vector<glm::vec3> bodyTrack(const Clip& clip, const HumanoidMapping& mapping, int joint) {
  return bodyTrack(computeModelTracks(clip, bodyTrackJoints(mapping, joint)), mapping, joint);
}

std::vector<glm::vec3> bodyCentreTrack(const ModelTracks& tracks, const HumanoidMapping& mapping) {
  const int upper = upperBodyJoint(mapping);
  if (upper < 0) {
    return std::vector<glm::vec3>(static_cast<size_t>(tracks.frame_count), glm::vec3(0.0F));
  }
  std::vector<glm::vec3> centre = bodyTrack(tracks, mapping, upper);
  for (glm::vec3& p : centre) {
    p *= 0.5F; // the hips are the body-space origin
  }
  return centre;
}

} // namespace emotionize
