#include "emotion/profile_schema.hpp"

namespace emotionize {
namespace {

using Member = double SpeedSettings::*;

ProfileKey text(std::string path, bool required, std::string meaning,
                std::string EmotionProfile::*member) {
  ProfileKey key;
  key.path = std::move(path);
  key.kind = KeyKind::text;
  key.required = required;
  key.meaning = std::move(meaning);
  key.text = [member](EmotionProfile& p) -> std::string& { return p.*member; };
  return key;
}

// `field` is a generic accessor, callable on a const and a mutable profile.
template <class Field>
ProfileKey number(std::string path, double min, double max, std::string unit, std::string meaning,
                  IntensityRule rule, Field field) {
  ProfileKey key;
  key.path = std::move(path);
  key.min = min;
  key.max = max;
  key.unit = std::move(unit);
  key.meaning = std::move(meaning);
  key.rule = rule;
  key.get = [field](const EmotionProfile& p) -> std::optional<double> { return field(p); };
  key.set = [field](EmotionProfile& p, double v) { field(p) = v; };
  return key;
}

constexpr double kMaxFactor = 4.0;
constexpr double kMinTempo = 0.1;
constexpr double kMaxOffsetDeg = 60.0;
constexpr double kMaxTrunkFlexionDeg = 45.0;
constexpr double kMaxArmOffsetDeg = 60.0;
constexpr double kMaxShoulderOffsetDeg = 30.0;
constexpr double kMinStride = 0.5;
constexpr double kMaxStride = 2.0;

void addSpeed(std::vector<ProfileKey>& keys) {
  const auto speed = [](Member m) {
    return [m](auto& p) -> auto& {
      return p.speed.*m;
    };
  };
  keys.push_back(number("/speed/tempo_factor", kMinTempo, kMaxFactor, "factor",
                        "overall tempo: every period's duration is divided by it (2 = twice as "
                        "fast)",
                        IntensityRule::power, speed(&SpeedSettings::tempo_factor)));
  keys.push_back(number("/speed/outgoing_factor", kMinTempo, kMaxFactor, "factor",
                        "extra tempo of periods moving away from the body", IntensityRule::power,
                        speed(&SpeedSettings::outgoing_factor)));
  keys.push_back(number("/speed/incoming_factor", kMinTempo, kMaxFactor, "factor",
                        "extra tempo of periods moving towards the body", IntensityRule::power,
                        speed(&SpeedSettings::incoming_factor)));
  keys.push_back(number("/speed/hold_factor", kMinTempo, kMaxFactor, "factor",
                        "extra tempo of periods where the main end effector is nearly still",
                        IntensityRule::power, speed(&SpeedSettings::hold_factor)));
  keys.push_back(number("/speed/acceleration_sharpness", -1.0, 1.0, "-1..1",
                        "shape of the time warp inside a period: -1 sustained (even end-"
                        "effector velocity), 0 as captured, 1 sudden (velocity peaks sharpened)",
                        IntensityRule::linear, speed(&SpeedSettings::acceleration_sharpness)));
}

void addRange(std::vector<ProfileKey>& keys) {
  using RangeMember = double RangeSettings::*;
  const auto range = [](RangeMember m) {
    return [m](auto& p) -> auto& {
      return p.range.*m;
    };
  };
  const char* categories[] = {"A", "B", "C"};
  const RangeMember members[] = {&RangeSettings::scale_A, &RangeSettings::scale_B,
                                 &RangeSettings::scale_C};
  const char* who[] = {"forearms and hands", "shoulders, upper arms and thighs",
                       "spine, neck, head, hips, shins, feet and toes"};
  for (int c = 0; c < 3; ++c) {
    keys.push_back(number(std::string("/range/scale_") + categories[c], 0.0, kMaxFactor, "factor",
                          std::string("rotation about the period's mean pose, category ") +
                              categories[c] + " (" + who[c] + "); 1 unchanged, 0 the mean pose",
                          IntensityRule::power, range(members[c])));
  }
  for (const RoleInfo& info : roleTable()) {
    const int index = static_cast<int>(info.role);
    ProfileKey key;
    key.path = "/range/roles/" + std::string(info.name);
    key.min = 0.0;
    key.max = kMaxFactor;
    key.unit = "factor";
    key.meaning = "overrides the category scale for this role (category " +
                  std::string(categoryName(info.category)) + ")";
    key.rule = IntensityRule::power;
    key.get = [index](const EmotionProfile& p) { return p.range.role_scale[index]; };
    key.set = [index](EmotionProfile& p, double v) { p.range.role_scale[index] = v; };
    keys.push_back(std::move(key));
  }
  keys.push_back(number("/range/bounce_scale", 0.0, kMaxFactor, "factor",
                        "vertical hips motion about its period mean height", IntensityRule::power,
                        range(&RangeSettings::bounce_scale)));
}

void addPosture(std::vector<ProfileKey>& keys) {
  using OffsetMember = double PostureOffset::*;
  for (int g = 0; g < kPostureGroupCount; ++g) {
    const auto group = static_cast<PostureGroup>(g);
    const std::string base = "/posture/" + std::string(postureGroupName(group));
    const bool limb = group == PostureGroup::shoulders || group == PostureGroup::upper_arms;
    const auto field = [g](OffsetMember m) {
      return [ g, m ](auto& p) -> auto& {
        return p.posture.groups[g].*m;
      };
    };
    keys.push_back(number(base + "/pitch_deg", -kMaxOffsetDeg, kMaxOffsetDeg, "degrees",
                          limb ? "about the character's right axis; positive swings the limb "
                                 "forward"
                               : "about the character's right axis; positive bends forward",
                          IntensityRule::linear, field(&PostureOffset::pitch_deg)));
    keys.push_back(number(base + "/yaw_deg", -kMaxOffsetDeg, kMaxOffsetDeg, "degrees",
                          limb ? "about the up axis, mirrored per side; positive moves the limb "
                                 "forward"
                               : "about the up axis; positive turns to the character's left",
                          IntensityRule::linear, field(&PostureOffset::yaw_deg)));
    keys.push_back(number(base + "/roll_deg", -kMaxOffsetDeg, kMaxOffsetDeg, "degrees",
                          limb ? "about the forward axis, mirrored per side; positive lifts the "
                                 "limb away from the body"
                               : "about the forward axis; positive tilts to the character's "
                                 "right",
                          IntensityRule::linear, field(&PostureOffset::roll_deg)));
    ProfileKey flag;
    flag.path = base + "/compensate_children";
    flag.kind = KeyKind::boolean;
    flag.meaning = "keep the orientation of the joints below the group as it was (the thesis's "
                   "Orientation_child · Mod⁻¹)";
    flag.flag = [g](EmotionProfile& p) -> bool& { return p.posture.groups[g].compensate_children; };
    keys.push_back(std::move(flag));
  }
}

void addActing(std::vector<ProfileKey>& keys) {
  using ActingMember = double ActingSettings::*;
  const auto acting = [](ActingMember m) {
    return [m](auto& p) -> auto& {
      return p.acting.*m;
    };
  };
  keys.push_back(number("/trunk/flexion_deg", -kMaxTrunkFlexionDeg, kMaxTrunkFlexionDeg, "degrees",
                        "forward bend of the trunk, spread evenly over the mapped spine, chest, "
                        "upperChest and neck (about the character's right axis; positive "
                        "forward); the head and shoulders keep their orientation",
                        IntensityRule::linear, acting(&ActingSettings::trunk_flexion_deg)));
  keys.push_back(number("/arms/elbow_flexion_deg", -kMaxArmOffsetDeg, kMaxArmOffsetDeg, "degrees",
                        "constant elbow flexion on both sides, about each elbow's hinge axis "
                        "measured from the clip; positive bends more (never past straight)",
                        IntensityRule::linear, acting(&ActingSettings::elbow_flexion_deg)));
  keys.push_back(number("/arms/abduction_deg", -kMaxArmOffsetDeg, kMaxArmOffsetDeg, "degrees",
                        "constant upper-arm abduction on both sides, about the forward axis; "
                        "positive away from the body (the forearm follows)",
                        IntensityRule::linear, acting(&ActingSettings::arm_abduction_deg)));
  keys.push_back(number("/shoulders/elevation_deg", -kMaxShoulderOffsetDeg, kMaxShoulderOffsetDeg,
                        "degrees",
                        "shoulder joints raised (positive) or dropped, about the forward axis; "
                        "the arms keep their direction",
                        IntensityRule::linear, acting(&ActingSettings::shoulder_elevation_deg)));
  keys.push_back(number("/shoulders/protraction_deg", -kMaxShoulderOffsetDeg, kMaxShoulderOffsetDeg,
                        "degrees",
                        "shoulder joints brought forward (positive) or back, about the up "
                        "axis; the arms keep their direction",
                        IntensityRule::linear, acting(&ActingSettings::shoulder_protraction_deg)));
  keys.push_back(number("/stride/factor", kMinStride, kMaxStride, "factor",
                        "locomotion: the hips' horizontal travel and the footprints scaled "
                        "together, the feet planted on the new footprints (--keep-path keeps "
                        "the source's)",
                        IntensityRule::power, acting(&ActingSettings::stride_factor)));
}

std::vector<ProfileKey> buildSchema() {
  std::vector<ProfileKey> keys;
  keys.push_back(
      text("/name", true, "the emotion's name, as used by --emotion", &EmotionProfile::name));
  keys.push_back(
      text("/description", false, "one line for --list-emotions", &EmotionProfile::description));
  keys.push_back(text("/source", false,
                      "provenance: the study, data or person the numbers "
                      "come from",
                      &EmotionProfile::source));
  addSpeed(keys);
  addRange(keys);
  addPosture(keys);
  addActing(keys);
  return keys;
}

} // namespace

const std::vector<ProfileKey>& profileSchema() {
  static const std::vector<ProfileKey> keys = buildSchema();
  return keys;
}

const ProfileKey* findProfileKey(std::string_view path) {
  for (const ProfileKey& key : profileSchema()) {
    if (key.path == path) {
      return &key;
    }
  }
  return nullptr;
}

} // namespace emotionize
