#pragma once
// An emotion profile: the settings of the three modifiers (range, posture, speed) plus where
// the numbers came from. Profiles are data (emotions/*.json, parsed strictly by
// emotion/profile_parser.hpp); every field's key, default, unit and allowed range is listed
// once in emotion/profile_schema.hpp, from which emotions/REFERENCE.md is generated.
//
// Identity: the default-constructed settings change nothing (factors 1, offsets 0,
// sharpness 0). scaleIntensity() moves every parameter away from its identity value.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapping/humanoid_role.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// Speed: thesis equation 5. Each period's new duration = old / (tempo_factor × the factor of
// its category); within the period the time warp is shaped by acceleration_sharpness.
struct SpeedSettings {
  double tempo_factor = 1.0;    // > 1 faster
  double outgoing_factor = 1.0; // extra factor for periods moving away from the body
  double incoming_factor = 1.0; // ... towards the body
  double hold_factor = 1.0;     // ... nearly still
  // -1 sustained (even effector velocity), 0 as captured, +1 sudden (velocity peaks sharpened).
  double acceleration_sharpness = 0.0;

  [[nodiscard]] double factorFor(PeriodCategory category) const;
};

// Range: each mapped joint's rotation about its period's mean pose is scaled by the factor of
// its range category (A, B, C: roleInfo(role).category), or by its per-role override.
struct RangeSettings {
  double scale_A = 1.0;
  double scale_B = 1.0;
  double scale_C = 1.0;
  std::array<std::optional<double>, kRoleCount> role_scale{}; // overrides, by Role
  double bounce_scale = 1.0; // vertical hips motion about its period mean height

  [[nodiscard]] double scaleFor(Role role) const;
};

// Posture: offsets in the character frame, degrees, applied at the group's joints (a
// rotation of the joint and everything below it). Centre joints: pitch about the right axis
// (positive bends forward), yaw about up (positive turns to the character's left), roll about
// forward (positive tilts to the character's right). Shoulders and upper arms, mirrored so a
// value means the same on both sides: pitch positive swings the limb forward, yaw positive
// moves its outer end forward (protraction), roll positive lifts it away from the body
// (raised shoulders, spread arms).
struct PostureOffset {
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
  double roll_deg = 0.0;
  // Keeps the orientation of the group's children (outside the group) as it was before this
  // offset: the thesis's Orientation_child · Mod⁻¹.
  bool compensate_children = false;

  [[nodiscard]] bool isIdentity() const {
    return pitch_deg == 0.0 && yaw_deg == 0.0 && roll_deg == 0.0;
  }
};

enum class PostureGroup { spine, chest, neck, head, shoulders, upper_arms };
inline constexpr int kPostureGroupCount = 6;

[[nodiscard]] std::string_view postureGroupName(PostureGroup group); // "upper_arms"
// The roles a group's offset is spread over, in the order listed; a group applies to those
// of them the rig maps. spine: spine, chest, upperChest; chest: chest, upperChest.
[[nodiscard]] std::vector<Role> postureGroupRoles(PostureGroup group);

struct PostureSettings {
  std::array<PostureOffset, kPostureGroupCount> groups{};

  [[nodiscard]] const PostureOffset& operator[](PostureGroup g) const {
    return groups[static_cast<int>(g)];
  }
  [[nodiscard]] PostureOffset& operator[](PostureGroup g) { return groups[static_cast<int>(g)]; }
};

// What acting changes beyond range, posture and speed (issue 14), in anatomical terms; each
// is its own modifier (modify/trunk_flexion.hpp, arm_carriage.hpp, shoulder_offset.hpp,
// stride.hpp). Degrees; the identity is 0 (factor: 1).
struct ActingSettings {
  // Forward bend of the trunk, spread evenly over the mapped spine, chest, upperChest and neck
  // (about the character's right axis), the head and shoulders keeping their orientation.
  double trunk_flexion_deg = 0.0;
  // A constant elbow flexion (about each elbow's own hinge axis, positive bends more) and
  // upper-arm abduction (about the forward axis, positive away from the body) on both sides.
  double elbow_flexion_deg = 0.0;
  double arm_abduction_deg = 0.0;
  // Shoulder girdle (shoulder joints) raised and brought forward, the arms keeping their
  // direction: where the arm hangs from moves, not where it points.
  double shoulder_elevation_deg = 0.0;
  double shoulder_protraction_deg = 0.0;
  // Locomotion: root travel and footprints scaled together (1 unchanged).
  double stride_factor = 1.0;
};

// A per-class section of a profile (/locomotion, /gesture): the keys it overrides, by their
// base path ("/range/scale_A"), with their values.
struct ProfileSection {
  bool present = false; // the profile has this section (it may be empty)
  std::map<std::string, double> numbers;
  std::map<std::string, bool> flags;
};

struct EmotionProfile {
  std::string name;
  std::string description;
  std::string source;         // provenance: the study, data or person the numbers come from
  std::filesystem::path file; // where it was loaded from; empty when parsed from a string
  SpeedSettings speed;
  RangeSettings range;
  PostureSettings posture;
  ActingSettings acting;
  std::array<ProfileSection, 2> sections{}; // by ActionClass (locomotion, gesture)

  [[nodiscard]] const ProfileSection& section(ActionClass action) const {
    return sections[static_cast<int>(action)];
  }
  [[nodiscard]] ProfileSection& section(ActionClass action) {
    return sections[static_cast<int>(action)];
  }
};

// The profile for a clip of class `action`: the shared base with that class's section applied
// over it; the result has no sections.
[[nodiscard]] EmotionProfile profileForAction(const EmotionProfile& profile, ActionClass action);

// 0 gives the identity, 1 the profile as it is, 2 exaggerates: multiplicative factors become
// factor^intensity, additive values (degrees, sharpness) value × intensity, in the base and in
// every section alike. Flags and texts are kept.
[[nodiscard]] EmotionProfile scaleIntensity(const EmotionProfile& profile, double intensity);

} // namespace emotionize
