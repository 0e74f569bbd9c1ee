#include "emotion/profile.hpp"

#include <cmath>

#include "emotion/profile_schema.hpp"

namespace emotionize {

double SpeedSettings::factorFor(PeriodCategory category) const {
  switch (category) {
  case PeriodCategory::outgoing: return outgoing_factor;
  case PeriodCategory::incoming: return incoming_factor;
  case PeriodCategory::hold: return hold_factor;
  }
  return hold_factor;
}

double RangeSettings::scaleFor(Role role) const {
  if (const auto& override = role_scale[static_cast<int>(role)]) {
    return *override;
  }
  switch (roleInfo(role).category) {
  case RangeCategory::A: return scale_A;
  case RangeCategory::B: return scale_B;
  case RangeCategory::C: return scale_C;
  }
  return scale_C;
}

std::string_view postureGroupName(PostureGroup group) {
  switch (group) {
  case PostureGroup::spine: return "spine";
  case PostureGroup::chest: return "chest";
  case PostureGroup::neck: return "neck";
  case PostureGroup::head: return "head";
  case PostureGroup::shoulders: return "shoulders";
  case PostureGroup::upper_arms: return "upper_arms";
  }
  return "spine";
}

std::vector<Role> postureGroupRoles(PostureGroup group) {
  switch (group) {
  case PostureGroup::spine: return {Role::spine, Role::chest, Role::upperChest};
  case PostureGroup::chest: return {Role::chest, Role::upperChest};
  case PostureGroup::neck: return {Role::neck};
  case PostureGroup::head: return {Role::head};
  case PostureGroup::shoulders: return {Role::leftShoulder, Role::rightShoulder};
  case PostureGroup::upper_arms: return {Role::leftUpperArm, Role::rightUpperArm};
  }
  return {};
}

namespace {

double scaled(const ProfileKey& key, double value, double intensity) {
  return key.rule == IntensityRule::power ? std::pow(value, intensity) : value * intensity;
}

} // namespace

EmotionProfile profileForAction(const EmotionProfile& profile, ActionClass action) {
  EmotionProfile out = profile;
  const ProfileSection& section = profile.section(action);
  for (const auto& [path, value] : section.numbers) {
    if (const ProfileKey* key = findProfileKey(path)) {
      key->set(out, value);
    }
  }
  for (const auto& [path, value] : section.flags) {
    if (const ProfileKey* key = findProfileKey(path)) {
      key->flag(out) = value;
    }
  }
  out.sections = {};
  return out;
}

EmotionProfile scaleIntensity(const EmotionProfile& profile, double intensity) {
  EmotionProfile out = profile;
  for (const ProfileKey& key : profileSchema()) {
    if (key.kind != KeyKind::number) {
      continue;
    }
    if (const std::optional<double> value = key.get(out)) {
      key.set(out, scaled(key, *value, intensity));
    }
  }
  for (ProfileSection& section : out.sections) {
    for (auto& [path, value] : section.numbers) {
      if (const ProfileKey* key = findProfileKey(path)) {
        value = scaled(*key, value, intensity);
      }
    }
  }
  return out;
}

} // namespace emotionize
