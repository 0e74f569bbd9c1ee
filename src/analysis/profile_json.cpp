#include "analysis/profile_json.hpp"

#include <cmath>

#include "emotion/profile_schema.hpp"
#include "segment/action_class.hpp"

namespace emotionize {

nlohmann::ordered_json profileToJson(const EmotionProfile& profile) {
  using Pointer = nlohmann::ordered_json::json_pointer;
  const EmotionProfile identity;
  EmotionProfile scratch = profile; // the schema's text and flag accessors take a mutable one
  EmotionProfile identityScratch = identity;
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const ProfileKey& key : profileSchema()) {
    switch (key.kind) {
    case KeyKind::text: out[Pointer(key.path)] = key.text(scratch); break;
    case KeyKind::boolean:
      if (key.flag(scratch) != key.flag(identityScratch)) {
        out[Pointer(key.path)] = key.flag(scratch);
      }
      break;
    case KeyKind::number: {
      const std::optional<double> value = key.get(profile);
      if (value && value != key.get(identity)) {
        out[Pointer(key.path)] = std::round(*value * 1000.0) / 1000.0;
      }
      break;
    }
    }
  }
  for (const ActionClass action : kActionClasses) {
    const ProfileSection& section = profile.section(action);
    if (!section.present) {
      continue;
    }
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const auto& [path, value] : section.numbers) {
      object[Pointer(path)] = std::round(value * 1000.0) / 1000.0;
    }
    for (const auto& [path, value] : section.flags) {
      object[Pointer(path)] = value;
    }
    out[std::string(actionClassName(action))] = std::move(object);
  }
  return out;
}

std::string formatProfile(const EmotionProfile& profile) {
  return profileToJson(profile).dump(2) + "\n";
}

} // namespace emotionize
