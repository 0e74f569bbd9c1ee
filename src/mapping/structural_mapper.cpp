#include "mapping/structural_mapper.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "mapping/character_frame.hpp"
#include "mapping/limb_roles.hpp"

namespace emotionize {
namespace {

// A branch counts when it reaches at least this fraction of the joint's longest branch.
constexpr float kSignificantReach = 0.1F;
// Joints closer than this fraction of the limb's reach to the previous one sit on it.
constexpr float kCoincident = 0.02F;

struct Branch {
  int child = -1;
  float reach = 0.0F;
};

std::vector<Branch> significantBranches(const RigView& rig, int joint) {
  std::vector<Branch> branches;
  float longest = 0.0F;
  for (const int child : rig.jointChildren(joint)) {
    const float r = rig.reach(joint, child);
    branches.push_back({child, r});
    longest = std::max(longest, r);
  }
  std::erase_if(branches, [&](const Branch& b) {
    return !(b.reach > 0.0F) || b.reach < kSignificantReach * longest;
  });
  return branches;
}

// The two branches most alike in reach, ignoring `skip` (an index into branches, or -1).
std::optional<std::pair<int, int>> mostAlikePair(const std::vector<Branch>& branches, int skip) {
  std::optional<std::pair<int, int>> best;
  float bestDifference = 2.0F;
  for (int a = 0; a < static_cast<int>(branches.size()); ++a) {
    for (int b = a + 1; b < static_cast<int>(branches.size()); ++b) {
      if (a == skip || b == skip) {
        continue;
      }
      const float ra = branches[a].reach;
      const float rb = branches[b].reach;
      const float difference = std::abs(ra - rb) / std::max(ra, rb);
      if (difference < bestDifference) {
        bestDifference = difference;
        best = std::pair{a, b};
      }
    }
  }
  return best;
}

bool mayBranch(const RigView& rig, int joint) {
  return rig.jointChildren(joint).size() >= 3;
}

// The first joint (in skeleton order) at or below `top` with three or more significant
// branches.
int branchingBelow(const RigView& rig, int top) {
  std::vector<int> joints = rig.subtree(top);
  std::sort(joints.begin(), joints.end());
  for (const int j : joints) {
    if (mayBranch(rig, j) && significantBranches(rig, j).size() >= 3) {
      return j;
    }
  }
  return -1;
}

glm::vec3 subtreeCentroid(const RigView& rig, int joint) {
  const std::vector<int> joints = rig.subtree(joint);
  glm::vec3 sum{0.0F};
  for (const int j : joints) {
    sum += rig.position(j);
  }
  return sum / static_cast<float>(joints.size());
}

// The chain from `first` down the farthest-reaching child, end markers skipped.
std::vector<int> mainChain(const RigView& rig, int first) {
  std::vector<int> chain;
  for (int j = first; j >= 0;) {
    chain.push_back(j);
    int next = -1;
    float nextReach = -1.0F;
    for (const int child : rig.jointChildren(j)) {
      const float r = rig.reach(j, child);
      if (r > nextReach) {
        next = child;
        nextReach = r;
      }
    }
    j = next;
  }
  return chain;
}

struct LimbChain {
  int root = -1; // clavicle (arms) in front of the upper bone, or -1
  int upper = -1;
  int lower = -1;
  int end = -1;
  int tip = -1; // toes (legs)
};

std::optional<LimbChain> readLimb(const RigView& rig, int base, int first) {
  const std::vector<int> chain = mainChain(rig, first);
  const float eps = kCoincident * rig.reach(base, first);
  std::vector<int> distinct;
  glm::vec3 last = rig.position(base);
  for (const int j : chain) {
    if (glm::distance(rig.position(j), last) > eps) {
      distinct.push_back(j);
      last = rig.position(j);
    }
  }
  const auto length = [&](size_t i) {
    return glm::distance(rig.position(distinct[i]), rig.position(distinct[i + 1]));
  };
  std::optional<size_t> upper;
  float best = -1.0F;
  for (size_t i = 0; i < 2 && i + 2 < distinct.size(); ++i) {
    if (const float sum = length(i) + length(i + 1); sum > best) {
      best = sum;
      upper = i;
    }
  }
  if (!upper) {
    return std::nullopt;
  }
  LimbChain limb;
  limb.upper = distinct[*upper];
  limb.lower = distinct[*upper + 1];
  limb.end = distinct[*upper + 2];
  if (*upper + 3 < distinct.size()) {
    limb.tip = distinct[*upper + 3];
  }
  if (chain.front() != limb.upper) {
    limb.root = chain.front();
  }
  return limb;
}

void setLimb(RoleAssignments& roles, Limb limb, const LimbChain& chain) {
  const std::array<Role, 4> r = limbRoles(limb);
  const std::array<int, 4> joints =
      isArm(limb) ? std::array<int, 4>{chain.root, chain.upper, chain.lower, chain.end}
                  : std::array<int, 4>{chain.upper, chain.lower, chain.end, chain.tip};
  for (size_t i = 0; i < 4; ++i) {
    roles[static_cast<int>(r[i])] = {joints[i],
                                     joints[i] >= 0 ? MatchSource::structure : MatchSource::none};
  }
}

void swapLimbs(RoleAssignments& roles, Limb a, Limb b) {
  const std::array<Role, 4> ra = limbRoles(a);
  const std::array<Role, 4> rb = limbRoles(b);
  for (size_t i = 0; i < 4; ++i) {
    std::swap(roles[static_cast<int>(ra[i])], roles[static_cast<int>(rb[i])]);
  }
}

struct Trunk {
  int hips = -1;
  int chest = -1; // where arms and head branch
  std::pair<int, int> legs;
  std::pair<int, int> arms;
  int headBranch = -1;
};

std::optional<Trunk> findTrunk(const RigView& rig) {
  for (int hips = 0; hips < rig.size(); ++hips) {
    if (!mayBranch(rig, hips)) {
      continue;
    }
    const std::vector<Branch> lower = significantBranches(rig, hips);
    if (lower.size() < 3) {
      continue;
    }
    for (int t = 0; t < static_cast<int>(lower.size()); ++t) {
      const int chest = branchingBelow(rig, lower[t].child);
      const auto legs = mostAlikePair(lower, t);
      if (chest < 0 || !legs) {
        continue;
      }
      const std::vector<Branch> upper = significantBranches(rig, chest);
      const glm::vec3 spineDir = rig.position(chest) - rig.position(hips);
      int head = -1;
      float headScore = -1e30F;
      for (int u = 0; u < static_cast<int>(upper.size()); ++u) {
        const float score =
            glm::dot(subtreeCentroid(rig, upper[u].child) - rig.position(chest), spineDir);
        if (score > headScore) {
          headScore = score;
          head = u;
        }
      }
      const auto arms = mostAlikePair(upper, head);
      if (!arms) {
        continue;
      }
      return Trunk{hips,
                   chest,
                   {lower[legs->first].child, lower[legs->second].child},
                   {upper[arms->first].child, upper[arms->second].child},
                   upper[head].child};
    }
  }
  return std::nullopt;
}

// Down the head branch while it is a single chain; the head is where it ends or branches.
int headOf(const RigView& rig, int headBranch) {
  int j = headBranch;
  for (std::vector<int> next = rig.jointChildren(j); next.size() == 1;
       next = rig.jointChildren(j)) {
    j = next.front();
  }
  return j;
}

std::string name(const RigView& rig, int joint) {
  return "'" + rig.skeleton().names[joint] + "'";
}

} // namespace

StructuralMapping mapByStructure(const RigView& rig) {
  StructuralMapping out;
  const std::optional<Trunk> trunk = findTrunk(rig);
  if (!trunk) {
    out.problems.push_back("no joint branches into two legs and a spine that carries two arms "
                           "and a head (the skeleton has " +
                           std::to_string(rig.size()) + " joints)");
    return out;
  }
  out.roles[static_cast<int>(Role::hips)] = {trunk->hips, MatchSource::structure};
  out.roles[static_cast<int>(Role::head)] = {headOf(rig, trunk->headBranch),
                                             MatchSource::structure};
  const std::array<std::pair<Limb, int>, 4> limbs{{{Limb::leftLeg, trunk->legs.first},
                                                   {Limb::rightLeg, trunk->legs.second},
                                                   {Limb::leftArm, trunk->arms.first},
                                                   {Limb::rightArm, trunk->arms.second}}};
  for (const auto& [limb, first] : limbs) {
    const int base = isArm(limb) ? trunk->chest : trunk->hips;
    if (const auto chain = readLimb(rig, base, first)) {
      setLimb(out.roles, limb, *chain);
    } else {
      out.problems.push_back("the limb starting at " + name(rig, first) +
                             " has fewer than three joints");
    }
  }
  const std::optional<BodyAxes> axes = bodyAxes(rig, out.roles);
  if (!axes) {
    out.problems.push_back("left and right cannot be told apart without head and feet");
    return out;
  }
  // Swap each pair whose provisional "left" lies on the character's right.
  const auto onRight = [&](Role a, Role b) {
    const int ja = out.roles[static_cast<int>(a)].joint;
    const int jb = out.roles[static_cast<int>(b)].joint;
    return ja >= 0 && jb >= 0 && glm::dot(rig.position(ja) - rig.position(jb), axes->right) > 0.0F;
  };
  if (onRight(Role::leftUpperLeg, Role::rightUpperLeg)) {
    swapLimbs(out.roles, Limb::leftLeg, Limb::rightLeg);
  }
  if (onRight(Role::leftUpperArm, Role::rightUpperArm)) {
    swapLimbs(out.roles, Limb::leftArm, Limb::rightArm);
  }
  return out;
}

} // namespace emotionize
