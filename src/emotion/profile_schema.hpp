#pragma once
// Every key an emotion profile may hold, once: its JSON pointer, type, allowed range, unit,
// meaning and how --intensity scales it. The strict parser, scaleIntensity() and the generated
// emotions/REFERENCE.md all read this table, so they cannot disagree.
//
// Objects are implied by the paths ("/speed/tempo_factor" makes "/speed" an object). Every
// key is optional except /name; a missing key keeps the identity default of EmotionProfile.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "emotion/profile.hpp"

namespace emotionize {

enum class KeyKind { text, number, boolean };
// How --intensity x moves a number from its identity: factor^x, or value × x.
enum class IntensityRule { power, linear };

struct ProfileKey {
  std::string path; // JSON pointer: "/range/scale_B"
  KeyKind kind = KeyKind::number;
  bool required = false;
  double min = 0.0; // numbers: the closed interval [min, max]
  double max = 0.0;
  std::string unit;
  std::string meaning;
  IntensityRule rule = IntensityRule::power;
  // Numbers: the value (nullopt for an override that is not set) and its setter.
  std::function<std::optional<double>(const EmotionProfile&)> get;
  std::function<void(EmotionProfile&, double)> set;
  // Texts and flags.
  std::function<std::string&(EmotionProfile&)> text;
  std::function<bool&(EmotionProfile&)> flag;
};

[[nodiscard]] const std::vector<ProfileKey>& profileSchema();

// The key at a base path ("/range/scale_A"), or nullptr.
[[nodiscard]] const ProfileKey* findProfileKey(std::string_view path);

// The per-class sections (/locomotion, /gesture): each may hold any number or flag key of the
// base under its own name ("/locomotion/range/scale_A"), overriding the base for clips of that
// class, named as segment/action_class.hpp actionClassName names it. Texts (/name,
// /description, /source) are the base's only.
inline constexpr ActionClass kActionClasses[] = {ActionClass::locomotion, ActionClass::gesture};

} // namespace emotionize
