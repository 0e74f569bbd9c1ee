#include "mapping/joint_mapper.hpp"

#include <algorithm>
#include <span>

#include "mapping/character_frame.hpp"
#include "mapping/limb_roles.hpp"
#include "mapping/name_mapper.hpp"
#include "mapping/rig_view.hpp"
#include "mapping/structural_mapper.hpp"
#include "mapping/torso.hpp"

namespace emotionize {
namespace {

constexpr float kUprightCosine = 0.866F; // 30 degrees

RoleAssignment& slot(RoleAssignments& roles, Role role) {
  return roles[static_cast<int>(role)];
}
int jointOf(const RoleAssignments& roles, Role role) {
  return roles[static_cast<int>(role)].joint;
}

std::string quoted(const Skeleton& skeleton, int joint) {
  return "'" + skeleton.names[joint] + "'";
}

std::string overridesWhere(const MappingOverrides& overrides, Role role) {
  const std::string key = overrides.pointer + "/" + std::string(roleName(role));
  return overrides.origin.empty() ? key : overrides.origin + ": " + key;
}

// The user's roles, checked against the skeleton.
Result<RoleAssignments> userRoles(const Clip& clip, const MappingOverrides& overrides) {
  RoleAssignments roles{};
  std::map<int, Role> taken;
  for (const auto& [role, jointName] : overrides.joints) {
    const int joint = clip.skeleton.find(jointName);
    if (joint < 0) {
      return Error{overridesWhere(overrides, role),
                   "no joint named '" + jointName + "' in clip '" + clip.name + "'"};
    }
    if (const auto it = taken.find(joint); it != taken.end()) {
      return Error{overridesWhere(overrides, role), "joint '" + jointName +
                                                        "' is already mapped to " +
                                                        std::string(roleName(it->second))};
    }
    taken.emplace(joint, role);
    slot(roles, role) = {joint, MatchSource::user};
  }
  return roles;
}

bool used(const RoleAssignments& roles, int joint) {
  return std::any_of(roles.begin(), roles.end(),
                     [&](const RoleAssignment& a) { return a.joint == joint; });
}

// Fills empty roles from `from`, skipping joints already taken.
void fillEmpty(RoleAssignments& roles, const RoleAssignments& from, std::span<const Role> which) {
  for (const Role role : which) {
    const RoleAssignment& candidate = from[static_cast<int>(role)];
    if (slot(roles, role).joint < 0 && candidate.joint >= 0 && !used(roles, candidate.joint)) {
      slot(roles, role) = candidate;
    }
  }
}

RoleAssignments merge(const RoleAssignments& user, const RoleAssignments& named,
                      const RoleAssignments& structural) {
  RoleAssignments roles = user;
  const std::array<Role, 2> center{Role::hips, Role::head};
  fillEmpty(roles, named, center);
  fillEmpty(roles, structural, center);
  for (const Limb limb : kLimbs) {
    const std::array<Role, 4> limbSet = limbRoles(limb);
    const bool namesComplete = limbComplete(named, limb);
    fillEmpty(roles, namesComplete || !limbComplete(structural, limb) ? named : structural,
              limbSet);
  }
  return roles;
}

// A left limb that lies to the right of its right twin: names and geometry disagree.
void checkSides(const RigView& rig, const RoleAssignments& roles, const BodyAxes& axes,
                std::vector<std::string>& warnings) {
  for (const auto& [left, right] : {std::pair{Role::leftUpperArm, Role::rightUpperArm},
                                    std::pair{Role::leftUpperLeg, Role::rightUpperLeg}}) {
    const RoleAssignment& l = roles[static_cast<int>(left)];
    const RoleAssignment& r = roles[static_cast<int>(right)];
    if (l.joint < 0 || r.joint < 0 ||
        (l.source == MatchSource::structure && r.source == MatchSource::structure)) {
      continue;
    }
    if (glm::dot(rig.position(l.joint) - rig.position(r.joint), axes.right) > 0.0F) {
      warnings.push_back(std::string(roleName(left)) + " " + quoted(rig.skeleton(), l.joint) +
                         " lies to the character's right of " + std::string(roleName(right)) + " " +
                         quoted(rig.skeleton(), r.joint) +
                         " (the rig may be mirrored; check it or supply --map FILE.json)");
    }
  }
}

void checkAgreement(const RigView& rig, const RoleAssignments& roles,
                    const RoleAssignments& structural, std::vector<std::string>& warnings) {
  for (const Limb limb : kLimbs) {
    if (!limbComplete(structural, limb)) {
      continue;
    }
    for (const Role role : requiredLimbRoles(limb)) {
      const RoleAssignment& chosen = roles[static_cast<int>(role)];
      const int suggested = jointOf(structural, role);
      if (chosen.source != MatchSource::name || chosen.joint == suggested ||
          chosen.joint == jointOf(structural, mirrorRole(role))) {
        continue;
      }
      warnings.push_back(std::string(roleName(role)) + ": the name says " +
                         quoted(rig.skeleton(), chosen.joint) + ", the structure suggests " +
                         quoted(rig.skeleton(), suggested));
    }
  }
}

std::string missingRoles(const RoleAssignments& roles) {
  std::string list;
  for (const RoleInfo& info : roleTable()) {
    if (info.required && jointOf(roles, info.role) < 0) {
      list += (list.empty() ? "" : ", ") + std::string(info.name);
    }
  }
  return list;
}

bool allRequiredFromUser(const RoleAssignments& roles) {
  return std::all_of(roleTable().begin(), roleTable().end(), [&](const RoleInfo& info) {
    return !info.required || roles[static_cast<int>(info.role)].source == MatchSource::user;
  });
}

constexpr std::string_view kHowToMap =
    "supply a mapping with --map FILE.json or a character file (role -> joint name, e.g. "
    "{\"hips\": \"pelvis\", \"leftUpperArm\": \"arm_L\"}; `emotionize map INPUT --write-json "
    "FILE.json` writes what was found as a starting point)";

} // namespace

Result<HumanoidMapping> mapHumanoid(const Clip& clip, const MappingOverrides& overrides) {
  Result<RoleAssignments> user = userRoles(clip, overrides);
  if (!user) {
    return user.error();
  }
  const RigView first = RigView::firstFrame(clip);
  const RoleAssignments named = mapByNames(first);
  const StructuralMapping structural = mapByStructure(first);
  RoleAssignments roles = merge(*user, named, structural.roles);
  assignTorso(first, roles);

  if (const std::string missing = missingRoles(roles); !missing.empty()) {
    std::string why;
    for (const std::string& problem : structural.problems) {
      why += "; " + problem;
    }
    return Error{clip.name, "not a humanoid rig: roles not found: " + missing + why + "; " +
                                std::string(kHowToMap)};
  }
  const RigView rest = RigView::restPose(clip.skeleton);
  const std::optional<std::string> firstProblem = humanoidShapeProblem(first, roles);
  const std::optional<std::string> restProblem = humanoidShapeProblem(rest, roles);
  if (firstProblem && restProblem && !allRequiredFromUser(roles)) {
    return Error{clip.name, "not a humanoid rig: " + *firstProblem + "; if it is one, " +
                                std::string(kHowToMap)};
  }

  HumanoidMapping mapping;
  mapping.roles = roles;
  // The rest pose when it stands upright, else whichever of the two stands at all.
  const std::optional<BodyAxes> restAxes = restProblem ? std::nullopt : bodyAxes(rest, roles);
  const bool restUpright = restAxes && restAxes->up.y > kUprightCosine;
  const bool useRest = restUpright || (firstProblem && restAxes);
  const RigView& pose = useRest ? rest : first;
  const std::optional<BodyAxes> axes = useRest ? restAxes : bodyAxes(first, roles);
  if (axes) {
    mapping.frame = measureFrame(pose, roles, *axes);
    checkSides(pose, roles, *axes, mapping.warnings);
    if (axes->forward_guessed) {
      mapping.warnings.emplace_back(
          "the feet and knees do not show which way the character faces; assumed +Z");
    }
  }
  checkAgreement(first, roles, structural.roles, mapping.warnings);
  return mapping;
}

} // namespace emotionize
