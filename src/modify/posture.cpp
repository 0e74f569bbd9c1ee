#include "modify/posture.hpp"

#include <algorithm>

#include "emotion/body_frame.hpp"
#include "modify/range.hpp"

namespace emotionize {
namespace {

// One group's share of an offset on one side: the model-space rotation every joint with the
// same key gets at a frame, computed once per frame.
struct OffsetKey {
  int group = 0;
  double share = 1.0; // 1/n for a group spread over n joints
  Side side = Side::center;
  bool operator==(const OffsetKey&) const = default;
};

struct JointPlan {
  std::vector<int> offsets; // indices into the keys, applied in this order
};

std::vector<JointPlan> planOffsets(const Clip& clip, const HumanoidMapping& mapping,
                                   const std::vector<OffsetGroup>& groups,
                                   std::vector<OffsetKey>& keys,
                                   std::vector<std::vector<int>>& groupJoints) {
  std::vector<JointPlan> plan(static_cast<size_t>(clip.jointCount()));
  keys.clear();
  groupJoints.assign(groups.size(), {});
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    std::vector<Role> mapped;
    for (const Role role : groups[g].roles) {
      const int joint = mapping.joint(role);
      if (joint >= 0 && joint < clip.jointCount()) {
        mapped.push_back(role);
        groupJoints[g].push_back(joint);
      }
    }
    if (groups[g].offset.isIdentity() || mapped.empty()) {
      continue;
    }
    // Side groups (shoulders, upper arms) apply the whole offset to each side; chains spread it.
    const bool sided = roleInfo(mapped.front()).side != Side::center;
    const double share = sided ? 1.0 : 1.0 / static_cast<double>(mapped.size());
    for (const Role role : mapped) {
      const OffsetKey key{g, share, roleInfo(role).side};
      auto found = std::find(keys.begin(), keys.end(), key);
      if (found == keys.end()) {
        found = keys.insert(keys.end(), key);
      }
      plan[mapping.joint(role)].offsets.push_back(static_cast<int>(found - keys.begin()));
    }
  }
  return plan;
}

bool inGroup(const std::vector<int>& joints, int joint) {
  return std::find(joints.begin(), joints.end(), joint) != joints.end();
}

// For each joint directly below a compensating group: the group's nearest ancestor outside the
// group, whose change the joint follows instead of the group's; -2 when not compensated (-1
// is a valid answer: the group starts at a root).
std::vector<int> compensationAnchors(const Clip& clip, const std::vector<OffsetGroup>& groups,
                                     const std::vector<std::vector<int>>& groupJoints) {
  std::vector<int> anchor(static_cast<size_t>(clip.jointCount()), -2);
  for (size_t g = 0; g < groups.size(); ++g) {
    const PostureOffset& offset = groups[g].offset;
    if (offset.isIdentity() || !offset.compensate_children) {
      continue;
    }
    const std::vector<int>& joints = groupJoints[g];
    for (int j = 0; j < clip.jointCount(); ++j) {
      const int parent = clip.skeleton.parents[j];
      if (parent < 0 || !inGroup(joints, parent) || inGroup(joints, j)) {
        continue;
      }
      int above = parent;
      while (above >= 0 && inGroup(joints, above)) {
        above = clip.skeleton.parents[above];
      }
      anchor[j] = above;
    }
  }
  return anchor;
}

// The joints the frame loop visits, in index order (parents first): those whose local
// rotation it rewrites and all their ancestors, whose model orientations it reads (an anchor
// is an ancestor too). No other joint changes, and nothing reads their orientations.
std::vector<int> visitedJoints(const Skeleton& skeleton, const std::vector<int>& rewritten) {
  std::vector<bool> visit(static_cast<size_t>(skeleton.size()), false);
  for (const int joint : rewritten) {
    for (int j = joint; j >= 0 && !visit[j]; j = skeleton.parents[j]) {
      visit[j] = true;
    }
  }
  std::vector<int> joints;
  for (int j = 0; j < skeleton.size(); ++j) {
    if (visit[j]) {
      joints.push_back(j);
    }
  }
  return joints;
}

} // namespace

glm::quat postureRotation(const PostureOffset& offset, Side side, const glm::vec3& right,
                          const glm::vec3& up, const glm::vec3& forward) {
  const auto pitch = static_cast<float>(glm::radians(offset.pitch_deg));
  const auto yaw = static_cast<float>(glm::radians(offset.yaw_deg));
  const auto roll = static_cast<float>(glm::radians(offset.roll_deg));
  // Signs so that the positive directions read as in PostureOffset's comment (see there).
  float pitchSign = -1.0F;
  float yawSign = 1.0F;
  float rollSign = 1.0F;
  if (side == Side::left) {
    pitchSign = 1.0F;
    yawSign = -1.0F;
  } else if (side == Side::right) {
    pitchSign = 1.0F;
    rollSign = -1.0F;
  }
  return glm::normalize(glm::angleAxis(pitchSign * pitch, right) *
                        glm::angleAxis(yawSign * yaw, up) *
                        glm::angleAxis(rollSign * roll, forward));
}

void applyPosture(Clip& clip, const HumanoidMapping& mapping, const PostureSettings& settings) {
  std::vector<OffsetGroup> groups;
  for (int g = 0; g < kPostureGroupCount; ++g) {
    groups.push_back({postureGroupRoles(static_cast<PostureGroup>(g)), settings.groups[g]});
  }
  applyOffsetGroups(clip, mapping, groups);
}

void applyOffsetGroups(Clip& clip, const HumanoidMapping& mapping,
                       const std::vector<OffsetGroup>& groups) {
  const bool identity = std::all_of(groups.begin(), groups.end(),
                                    [](const OffsetGroup& g) { return g.offset.isIdentity(); });
  if (identity || clip.frameCount() == 0) {
    return;
  }
  std::vector<OffsetKey> keys;
  std::vector<std::vector<int>> groupJoints;
  const std::vector<JointPlan> plan = planOffsets(clip, mapping, groups, keys, groupJoints);
  const std::vector<int> anchor = compensationAnchors(clip, groups, groupJoints);
  std::vector<int> rewritten;
  for (int j = 0; j < clip.jointCount(); ++j) {
    if (!plan[j].offsets.empty() || anchor[j] != -2) {
      rewritten.push_back(j);
    }
  }
  const std::vector<int> visited = visitedJoints(clip.skeleton, rewritten);
  const std::vector<FrameAxes> axes = characterAxesOverTime(clip, mapping);
  const int count = clip.jointCount();
  std::vector<glm::quat> original(static_cast<size_t>(count));
  std::vector<glm::quat> changed(static_cast<size_t>(count));
  std::vector<glm::quat> keyRotation(keys.size());
  for (int k = 0; k < clip.frameCount(); ++k) {
    for (size_t i = 0; i < keys.size(); ++i) {
      const glm::quat full = postureRotation(groups[keys[i].group].offset, keys[i].side,
                                             axes[k].right, axes[k].up, axes[k].forward);
      keyRotation[i] = scaleRotationAbout(full, glm::quat(1, 0, 0, 0), keys[i].share);
    }
    for (const int j : visited) {
      const int parent = clip.skeleton.parents[j];
      glm::quat& local = clip.local(k, j).rotation;
      const glm::quat parentOriginal = parent >= 0 ? original[parent] : glm::quat(1, 0, 0, 0);
      const glm::quat parentChanged = parent >= 0 ? changed[parent] : glm::quat(1, 0, 0, 0);
      original[j] = parentOriginal * local;
      glm::quat model = parentChanged * local;
      if (anchor[j] != -2) {
        // Follow only what changed above the group: Orientation_child · Mod⁻¹.
        const int a = anchor[j];
        const glm::quat above =
            a >= 0 ? changed[a] * glm::inverse(original[a]) : glm::quat(1, 0, 0, 0);
        model = above * original[j];
      }
      for (const int key : plan[j].offsets) {
        model = keyRotation[key] * model;
      }
      changed[j] = glm::normalize(model);
      if (plan[j].offsets.empty() && anchor[j] == -2) {
        continue; // an ancestor of a rewritten joint, unchanged itself: the local rotation stays
      }
      local = glm::normalize(glm::inverse(parentChanged) * changed[j]);
    }
  }
  // Only the rewritten joints changed; the others' tracks are continuous already.
  clip.makeHemisphereContinuous(rewritten);
}

} // namespace emotionize
