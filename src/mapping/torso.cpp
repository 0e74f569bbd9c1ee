#include "mapping/torso.hpp"

#include <algorithm>

#include "mapping/naming_presets.hpp"

namespace emotionize {
namespace {

int lowestCommonAncestor(const RigView& rig, int a, int b) {
  for (int j = a; j >= 0; j = rig.parent(j)) {
    if (rig.isAncestorOrSelf(j, b)) {
      return j;
    }
  }
  return -1;
}

bool isTorsoPart(BodyPart part) {
  return part == BodyPart::spine || part == BodyPart::chest || part == BodyPart::upperChest;
}

} // namespace

void assignTorso(const RigView& rig, RoleAssignments& roles) {
  const auto joint = [&](Role role) { return roles[static_cast<int>(role)].joint; };
  const int hips = joint(Role::hips);
  const int head = joint(Role::head);
  if (hips < 0 || head < 0) {
    return;
  }
  const std::vector<int> path = rig.pathBetween(hips, head);
  std::vector<std::optional<NamedPart>> named;
  named.reserve(path.size());
  for (const int j : path) {
    named.push_back(partFromName(rig.skeleton().names[j]));
  }
  size_t neckStart = path.size();
  for (size_t i = 0; i < path.size(); ++i) {
    if (named[i] && named[i]->part == BodyPart::neck) {
      neckStart = i;
      break;
    }
  }
  if (neckStart == path.size() && joint(Role::leftUpperArm) >= 0 &&
      joint(Role::rightUpperArm) >= 0) {
    const int branch =
        lowestCommonAncestor(rig, joint(Role::leftUpperArm), joint(Role::rightUpperArm));
    if (const auto it = std::find(path.begin(), path.end(), branch); it != path.end()) {
      neckStart = static_cast<size_t>(it - path.begin()) + 1;
    }
  }
  const auto used = [&](int j) {
    return std::any_of(roles.begin(), roles.end(),
                       [&](const RoleAssignment& a) { return a.joint == j; });
  };
  const auto assign = [&](Role role, size_t index, bool neckPart) {
    RoleAssignment& slot = roles[static_cast<int>(role)];
    if (slot.joint >= 0 || used(path[index])) {
      return;
    }
    const bool byName = named[index] && (neckPart ? named[index]->part == BodyPart::neck
                                                  : isTorsoPart(named[index]->part));
    slot = {path[index], byName ? MatchSource::name : MatchSource::structure};
  };
  const size_t torsoCount = neckStart;
  if (torsoCount >= 1) {
    assign(Role::spine, 0, false);
  }
  if (torsoCount >= 2) {
    assign(Role::chest, 1, false);
  }
  if (torsoCount >= 3) {
    assign(Role::upperChest, torsoCount - 1, false);
  }
  if (neckStart < path.size()) {
    assign(Role::neck, neckStart, true);
  }
}

} // namespace emotionize
