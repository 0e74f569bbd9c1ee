#pragma once
// Hand-written humanoid rigs for the mapping tests: one template body (metres, +Y up, facing
// +Z, its left side at +X) whose joints each naming convention renames. A template joint left
// out of the names is left out of the rig, its children hang from the nearest kept ancestor.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/clip.hpp"

namespace emotionize::test {

struct TemplateJoint {
  std::string key;    // the part of the template, e.g. "leftUpperArm", "leftHandEnd"
  std::string parent; // key of the parent, empty for the root
  glm::vec3 position; // model space, T-pose
};

// The template, parents before children. Keys beyond the roles: "root" (at the floor below the
// hips), "leftHipJoint" (a pelvis side bone at the hips), "headEnd", "leftHandEnd",
// "leftToesEnd", "leftArmTwist", "leftForeArmTwist", "leftIndex1".."leftIndex3" (and right).
inline std::vector<TemplateJoint> humanoidTemplate() {
  std::vector<TemplateJoint> joints{
      {"root", "", {0.0F, 0.0F, 0.0F}},
      {"hips", "root", {0.0F, 1.0F, 0.0F}},
      {"spine", "hips", {0.0F, 1.1F, 0.0F}},
      {"chest", "spine", {0.0F, 1.25F, 0.0F}},
      {"upperChest", "chest", {0.0F, 1.4F, 0.0F}},
      {"neck", "upperChest", {0.0F, 1.5F, 0.0F}},
      {"head", "neck", {0.0F, 1.6F, 0.02F}},
      {"headEnd", "head", {0.0F, 1.8F, 0.02F}},
  };
  for (const float sign : {1.0F, -1.0F}) {
    const std::string s = sign > 0.0F ? "left" : "right";
    const auto x = [&](float v) { return sign * v; };
    const std::vector<TemplateJoint> side{
        {s + "Shoulder", "upperChest", {x(0.04F), 1.45F, 0.0F}},
        {s + "UpperArm", s + "Shoulder", {x(0.18F), 1.45F, 0.0F}},
        {s + "ArmTwist", s + "UpperArm", {x(0.3F), 1.45F, 0.0F}},
        {s + "LowerArm", s + "UpperArm", {x(0.45F), 1.45F, 0.0F}},
        {s + "ForeArmTwist", s + "LowerArm", {x(0.57F), 1.45F, 0.0F}},
        {s + "Hand", s + "LowerArm", {x(0.7F), 1.45F, 0.0F}},
        {s + "Index1", s + "Hand", {x(0.78F), 1.45F, 0.02F}},
        {s + "Index2", s + "Index1", {x(0.82F), 1.45F, 0.02F}},
        {s + "Index3", s + "Index2", {x(0.85F), 1.45F, 0.02F}},
        {s + "HandEnd", s + "Hand", {x(0.8F), 1.45F, 0.0F}},
        {s + "HipJoint", "hips", {0.0F, 1.0F, 0.0F}},
        {s + "UpperLeg", s + "HipJoint", {x(0.1F), 0.95F, 0.0F}},
        {s + "LowerLeg", s + "UpperLeg", {x(0.1F), 0.52F, 0.01F}},
        {s + "Foot", s + "LowerLeg", {x(0.1F), 0.1F, 0.0F}},
        {s + "Toes", s + "Foot", {x(0.1F), 0.02F, 0.12F}},
        {s + "ToesEnd", s + "Toes", {x(0.1F), 0.02F, 0.2F}},
    };
    joints.insert(joints.end(), side.begin(), side.end());
  }
  return joints;
}

// The arm joints (upper arm down to the fingers) of one side hang `degrees` below the T-pose,
// turned about the shoulder joint: an A-pose.
inline glm::vec3 dropArm(const TemplateJoint& joint, float degrees) {
  const bool arm = joint.key.find("Arm") != std::string::npos ||
                   joint.key.find("Hand") != std::string::npos ||
                   joint.key.find("Index") != std::string::npos;
  if (!arm || joint.key.find("Shoulder") != std::string::npos) {
    return joint.position;
  }
  const float side = joint.position.x > 0.0F ? -1.0F : 1.0F;
  const glm::vec3 shoulder{-side * 0.18F, 1.45F, 0.0F};
  const float a = glm::radians(degrees) * side;
  const glm::vec3 d = joint.position - shoulder;
  return shoulder + glm::vec3{d.x * std::cos(a) - d.y * std::sin(a),
                              d.x * std::sin(a) + d.y * std::cos(a), d.z};
}

struct RigShape {
  bool mirror = false;       // every joint at -x, so "left" names lie on the character's right
  float arm_drop_deg = 0.0F; // 0: T-pose, 45: A-pose
};

// A one-frame clip (the rest pose) of the template joints named in `names` (key -> joint name).
inline Clip humanoidClip(const std::map<std::string, std::string>& names, RigShape shape = {}) {
  Clip clip;
  clip.name = "rig";
  std::map<std::string, int> index;
  std::map<std::string, std::string> parentOf;
  std::map<std::string, glm::vec3> position;
  for (const TemplateJoint& joint : humanoidTemplate()) {
    parentOf[joint.key] = joint.parent;
    const glm::vec3 p = dropArm(joint, shape.arm_drop_deg);
    position[joint.key] = shape.mirror ? glm::vec3{-p.x, p.y, p.z} : p;
    const auto named = names.find(joint.key);
    if (named == names.end()) {
      continue;
    }
    std::string parent = joint.parent;
    while (!parent.empty() && index.count(parent) == 0) {
      parent = parentOf[parent];
    }
    const int parentIndex = parent.empty() ? -1 : index[parent];
    const glm::vec3 origin = parent.empty() ? glm::vec3{0.0F} : position[parent];
    Transform rest;
    rest.translation = position[joint.key] - origin;
    index[joint.key] = clip.skeleton.add(named->second, parentIndex, rest);
  }
  clip.resizeFrames(1);
  return clip;
}

// Names for a rig whose joints are called by a pattern: prefix + part + suffix per side.
// `parts` maps template keys without side ("UpperArm", "Hand") to the convention's word, and
// center keys ("hips", "spine") to the full name.
struct SidedNames {
  std::string left_prefix, left_suffix, right_prefix, right_suffix;
};

inline std::map<std::string, std::string>
sidedNames(const std::map<std::string, std::string>& center,
           const std::map<std::string, std::string>& parts, const SidedNames& sides) {
  std::map<std::string, std::string> names = center;
  for (const auto& [part, word] : parts) {
    names["left" + part] = sides.left_prefix + word + sides.left_suffix;
    names["right" + part] = sides.right_prefix + word + sides.right_suffix;
  }
  return names;
}

} // namespace emotionize::test
