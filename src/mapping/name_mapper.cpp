#include "mapping/name_mapper.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <utility>

#include "mapping/limb_roles.hpp"
#include "mapping/naming_presets.hpp"

namespace emotionize {
namespace {

using Candidates = std::vector<int>;
using Predicate = std::function<bool(int)>;

class NameCandidates {
public:
  explicit NameCandidates(const RigView& rig) : rig_(rig) {
    for (int j = 0; j < rig.size(); ++j) {
      if (const auto named = partFromName(rig.skeleton().names[j])) {
        byPart_[{named->part, named->side}].push_back(j);
      }
    }
    resolveShoulders(Side::left);
    resolveShoulders(Side::right);
    // Joints with children first (leaves are often mesh nodes that share the joint's name),
    // then in skeleton order, which puts ancestors first.
    for (auto& [key, joints] : byPart_) {
      std::sort(joints.begin(), joints.end(), [&](int a, int b) {
        const bool leafA = rig.children(a).empty();
        const bool leafB = rig.children(b).empty();
        return leafA != leafB ? leafB : a < b;
      });
    }
  }

  [[nodiscard]] const Candidates& of(BodyPart part, Side side) const {
    static const Candidates kNone;
    const auto it = byPart_.find({part, side});
    return it == byPart_.end() ? kNone : it->second;
  }

  // Keeps only joints in the tree rooted at `root`.
  void restrictToTree(int root) {
    for (auto& [key, joints] : byPart_) {
      std::erase_if(joints, [&](int j) { return rig_.root(j) != root; });
    }
  }

private:
  // "Shoulder" is the clavicle when an upper arm is named below it, else the upper arm.
  void resolveShoulders(Side side) {
    const Candidates ambiguous = of(BodyPart::shoulderOrUpperArm, side);
    const Candidates upperArms = of(BodyPart::upperArm, side);
    for (const int joint : ambiguous) {
      const bool armBelow = std::any_of(upperArms.begin(), upperArms.end(), [&](int arm) {
        return arm != joint && rig_.isAncestorOrSelf(joint, arm);
      });
      byPart_[{armBelow ? BodyPart::shoulder : BodyPart::upperArm, side}].push_back(joint);
    }
    byPart_.erase({BodyPart::shoulderOrUpperArm, side});
  }

  const RigView& rig_;
  std::map<std::pair<BodyPart, Side>, Candidates> byPart_;
};

// The first candidate that satisfies `wanted`, else (when `fallback`) the first at all.
int pick(const Candidates& candidates, const Predicate& wanted, bool fallback) {
  for (const int joint : candidates) {
    if (wanted(joint)) {
      return joint;
    }
  }
  return fallback && !candidates.empty() ? candidates.front() : -1;
}

void mapLimb(const RigView& rig, const NameCandidates& names, Limb limb, RoleAssignments& out) {
  const Side side = limb == Limb::leftArm || limb == Limb::leftLeg ? Side::left : Side::right;
  const std::array<Role, 4> roles = limbRoles(limb);
  const auto ancestorOf = [&](int below) {
    return [&rig, below](int j) { return below >= 0 && rig.isAncestorOrSelf(j, below); };
  };
  const auto descendantOf = [&](int above) {
    return [&rig, above](int j) { return above >= 0 && rig.isAncestorOrSelf(above, j); };
  };
  const auto anyAncestorIn = [&](const Candidates& uppers) {
    return [&rig, &uppers](int j) {
      return std::any_of(uppers.begin(), uppers.end(),
                         [&](int u) { return u != j && rig.isAncestorOrSelf(u, j); });
    };
  };
  const auto set = [&](Role role, int joint) {
    out[static_cast<int>(role)] = {joint, joint >= 0 ? MatchSource::name : MatchSource::none};
  };

  if (isArm(limb)) {
    const Candidates& uppers = names.of(BodyPart::upperArm, side);
    const int lower = pick(names.of(BodyPart::lowerArm, side), anyAncestorIn(uppers), true);
    const int upper = pick(uppers, ancestorOf(lower), lower < 0);
    int hand = pick(names.of(BodyPart::hand, side), descendantOf(lower), lower < 0);
    if (hand < 0) {
      hand = pick(names.of(BodyPart::palm, side), descendantOf(lower), false);
    }
    set(roles[0], pick(names.of(BodyPart::shoulder, side), ancestorOf(upper), upper < 0));
    set(roles[1], upper);
    set(roles[2], lower);
    set(roles[3], hand);
    return;
  }
  const Candidates& uppers = names.of(BodyPart::upperLeg, side);
  const int lower = pick(names.of(BodyPart::lowerLeg, side), anyAncestorIn(uppers), true);
  const int upper = pick(uppers, ancestorOf(lower), lower < 0);
  // Some rigs keep the foot outside the leg chain (RobotExpressive's IK feet hang off the
  // root), so a foot elsewhere in the tree is accepted.
  const int foot = pick(names.of(BodyPart::foot, side), descendantOf(lower), true);
  set(roles[0], upper);
  set(roles[1], lower);
  set(roles[2], foot);
  set(roles[3], pick(names.of(BodyPart::toes, side), descendantOf(foot), false));
}

} // namespace

RoleAssignments mapByNames(const RigView& rig) {
  RoleAssignments out{};
  NameCandidates names(rig);
  const Candidates& hipsNamed = names.of(BodyPart::hips, Side::center);
  const int hips = hipsNamed.empty() ? -1 : hipsNamed.front();
  if (hips >= 0) {
    names.restrictToTree(rig.root(hips));
    out[static_cast<int>(Role::hips)] = {hips, MatchSource::name};
  }
  const int head = pick(
      names.of(BodyPart::head, Side::center),
      [&](int j) { return hips >= 0 && rig.isAncestorOrSelf(hips, j); }, true);
  if (head >= 0) {
    out[static_cast<int>(Role::head)] = {head, MatchSource::name};
  }
  for (const Limb limb : kLimbs) {
    mapLimb(rig, names, limb, out);
  }
  return out;
}

} // namespace emotionize
