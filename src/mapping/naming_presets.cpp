#include "mapping/naming_presets.hpp"

#include <array>

#include "mapping/name_normalizer.hpp"

namespace emotionize {
namespace {

struct CoreWord {
  std::string_view core;
  BodyPart part;
};

using enum BodyPart;

// Names without a side.
constexpr std::array<CoreWord, 15> kCenterWords{{
    {"hips", hips},
    {"hip", hips},
    {"pelvis", hips},
    {"spine", spine},
    {"abdomen", spine},
    {"lowerback", spine},
    {"torso", spine},
    {"back", spine},
    {"chest", chest},
    {"upperchest", upperChest},
    {"neck", neck},
    {"lowerneck", neck},
    {"upperneck", neck},
    {"head", head},
    {"waist", spine},
}};

// Names with a side.
constexpr std::array<CoreWord, 29> kSideWords{{
    {"clavicle", shoulder},
    {"collar", shoulder},
    {"collarbone", shoulder},
    {"shoulder", shoulderOrUpperArm},
    {"upperarm", upperArm},
    {"uparm", upperArm},
    {"arm", upperArm},
    {"shldr", upperArm},
    {"lowerarm", lowerArm},
    {"forearm", lowerArm},
    {"elbow", lowerArm},
    {"hand", hand},
    {"wrist", hand},
    {"palm", palm},
    {"upperleg", upperLeg},
    {"upleg", upperLeg},
    {"thigh", upperLeg},
    {"hip", upperLeg},
    {"lowerleg", lowerLeg},
    {"leg", lowerLeg},
    {"calf", lowerLeg},
    {"shin", lowerLeg},
    {"knee", lowerLeg},
    {"foot", foot},
    {"ankle", foot},
    {"toes", toes},
    {"toe", toes},
    {"toebase", toes},
    {"ball", toes},
}};

template <size_t N>
std::optional<BodyPart> lookUp(const std::array<CoreWord, N>& table, std::string_view core) {
  for (const CoreWord& word : table) {
    if (word.core == core) {
      return word.part;
    }
  }
  return std::nullopt;
}

} // namespace

std::optional<NamedPart> partFromName(std::string_view jointName) {
  const NormalizedName name = normalizeJointName(jointName);
  if (name.end_marker || name.side_clash || name.core.empty()) {
    return std::nullopt;
  }
  if (name.side == Side::center) {
    if (const auto part = lookUp(kCenterWords, name.core)) {
      return NamedPart{*part, Side::center};
    }
    return std::nullopt;
  }
  if (const auto part = lookUp(kSideWords, name.core)) {
    return NamedPart{*part, name.side};
  }
  return std::nullopt;
}

} // namespace emotionize
