#include "modify/foot_lock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/pose.hpp"
#include "modify/foot_drift.hpp"

namespace emotionize {
namespace {

// A planted leg is held to at most this fraction of its length, so the knee never locks
// perfectly straight (where its bend direction is undefined) and the pelvis takes up the rest.
constexpr float kReachFraction = 0.999F;
// Within this fraction of the leg length of its reach a planted leg straightens softly
// (softenedDistance).
constexpr float kSoftBand = 0.01F;
// The pelvis never drops more than this fraction of the leg length for a contact.
constexpr float kMaxLoweringFraction = 0.25F;
// Below this a floor violation is rounding, not a foot through the floor.
constexpr float kFloorTolerance_m = 1e-4F;

struct LegRoles {
  Side side;
  Role upper, lower, foot, toes;
};
constexpr LegRoles kLegRoles[] = {
    {Side::left, Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot, Role::leftToes},
    {Side::right, Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot, Role::rightToes},
};

float heightOf(const glm::vec3& p, const glm::vec3& up) {
  return glm::dot(p, up);
}

// The hip-target distance the leg is solved for, for a wanted `distance` and the leg's `reach`:
// the distance itself up to kSoftBand x `legLength` short of the reach (or up to
// `source_distance`, the time-warped source's own hip-ankle distance, where that is longer:
// the leg is never bent more than the source bends it), then approaching the reach
// exponentially (value and slope continuous), as ozz-animation's soft two-bone IK does: near
// full extension the knee's flexion changes steeply with the distance, so a pelvis rising
// towards the reach would snap the knee straight at many times the source's speed; softened,
// the pelvis takes up the rest gradually.
float softenedDistance(float distance, float reach, float legLength, float source_distance) {
  const float start = std::max(reach - kSoftBand * legLength, std::min(source_distance, reach));
  const float band = reach - start;
  if (distance <= start || band <= 0.0F) {
    return std::min(distance, reach);
  }
  return start + band * (1.0F - std::exp(-(distance - start) / band));
}

// How far the hips must drop along `up` so the leg (at kReachFraction of its length, and no
// straighter than its knee's range allows, softened near that reach: softenedDistance, with the
// time-warped source's hip-ankle distance `source_distance`) reaches the target; 0 when it
// already does.
float loweringNeeded(const std::vector<Transform>& model, const LegChain& leg,
                     const glm::vec3& target, const glm::vec3& up, float source_distance) {
  const IkChain& chain = leg.chain;
  const glm::vec3 hip = model[chain.upper].translation;
  const glm::vec3 knee = model[chain.lower].translation;
  const glm::vec3 ankle = model[chain.end].translation;
  const float legLength = glm::length(knee - hip) + glm::length(ankle - knee);
  float reach = kReachFraction * legLength;
  if (leg.knee) {
    const glm::vec3 axis = hingeAxisModel(*leg.knee, model[chain.lower].rotation);
    reach = std::min(reach,
                     hingeReach(hip, knee, ankle, axis, std::max(0.0F, leg.knee->min_flexion_rad)));
  }
  const glm::vec3 offset = hip - target;
  const float squared = glm::dot(offset, offset);
  reach = softenedDistance(std::sqrt(squared), reach, legLength, source_distance);
  if (squared <= reach * reach) {
    return 0.0F;
  }
  const float height = glm::dot(offset, up);
  const float horizontalSquared = std::max(0.0F, squared - height * height);
  const float drop = horizontalSquared >= reach * reach
                         ? height // as close as dropping can get
                         : height - std::sqrt(reach * reach - horizontalSquared);
  return std::clamp(drop, 0.0F, kMaxLoweringFraction * legLength);
}

// How far the hips must rise along `up` so the leg need not fold its knee past the deepest
// flexion its hinge allows (LegChain::fold_limit_rad) to reach the target; 0 when it need not
// (or has no hinge).
float raisingNeeded(const std::vector<Transform>& model, const LegChain& leg,
                    const glm::vec3& target, const glm::vec3& up) {
  if (!leg.knee) {
    return 0.0F;
  }
  const IkChain& chain = leg.chain;
  const glm::vec3 hip = model[chain.upper].translation;
  const glm::vec3 knee = model[chain.lower].translation;
  const glm::vec3 ankle = model[chain.end].translation;
  const glm::vec3 axis = hingeAxisModel(*leg.knee, model[chain.lower].rotation);
  const float closest = hingeReach(hip, knee, ankle, axis, leg.fold_limit_rad);
  const glm::vec3 offset = hip - target;
  const float height = glm::dot(offset, up);
  const float horizontalSquared = std::max(0.0F, glm::dot(offset, offset) - height * height);
  if (glm::dot(offset, offset) >= closest * closest || horizontalSquared >= closest * closest) {
    return 0.0F;
  }
  const float legLength = glm::length(knee - hip) + glm::length(ankle - knee);
  return std::clamp(std::sqrt(closest * closest - horizontalSquared) - height, 0.0F,
                    kMaxLoweringFraction * legLength);
}

// Moves the hips joint by `drop` metres down `up` in model space (up for a negative drop).
void lowerHips(const Skeleton& skeleton, std::span<Transform> local, int hips, float drop,
               const glm::vec3& up) {
  const int parent = skeleton.parents[hips];
  glm::vec3 delta = -drop * up;
  if (parent >= 0) {
    const Transform above = jointModel(skeleton, local, parent);
    delta = (glm::inverse(above.rotation) * delta) / above.scale;
  }
  local[hips].translation += delta;
}

struct Floors {
  float foot = 0.0F;
  float toes = 0.0F;
};

// The lowest height of each leg's foot and toes over the source's frames and over the
// time-warped source (interpolating between frames can dip a little below every sample).
std::vector<Floors> sourceFloors(const Clip& source, const WarpedSource& warped,
                                 const std::vector<LegChain>& legs, const glm::vec3& up) {
  std::vector<Floors> floors(
      legs.size(), {std::numeric_limits<float>::max(), std::numeric_limits<float>::max()});
  // positionOf(joint): the joint's model-space position in the pose at hand.
  const auto lower = [&](const auto& positionOf) {
    for (size_t i = 0; i < legs.size(); ++i) {
      floors[i].foot = std::min(floors[i].foot, heightOf(positionOf(legs[i].chain.end), up));
      if (legs[i].toes >= 0) {
        floors[i].toes = std::min(floors[i].toes, heightOf(positionOf(legs[i].toes), up));
      }
    }
  };
  std::vector<int> feet;
  for (const LegChain& leg : legs) {
    feet.insert(feet.end(), {leg.chain.end, leg.toes});
  }
  const JointSubset subset(source.skeleton, feet);
  std::vector<Transform> model;
  for (int k = 0; k < source.frameCount(); ++k) {
    localToModel(source.skeleton, framePose(source, k), subset, model);
    lower([&](int joint) { return model[joint].translation; });
  }
  for (int k = 0; k < warped.frameCount(); ++k) {
    lower([&](int joint) { return warped.model(k, joint).translation; });
  }
  return floors;
}

// Raises the foot (keeping its model orientation) until neither it nor its toes are below the
// source's floor. `footAndToes` holds the leg's foot and toes (with their ancestors); `model` is
// scratch space.
void keepAboveFloor(const Skeleton& skeleton, std::span<Transform> local, const LegChain& leg,
                    const JointSubset& footAndToes, const Floors& floor, const glm::vec3& up,
                    std::vector<Transform>& model) {
  localToModel(skeleton, local, footAndToes, model);
  const Transform foot = model[leg.chain.end];
  float deficit = floor.foot - heightOf(foot.translation, up);
  if (leg.toes >= 0) {
    deficit = std::max(deficit, floor.toes - heightOf(model[leg.toes].translation, up));
  }
  if (deficit > kFloorTolerance_m) {
    reachWithChain(skeleton, local, leg.chain,
                   {foot.translation + deficit * up, foot.rotation, 1.0F, std::nullopt, leg.knee});
  }
}

// Where the time-warped source's knee points at output frame k (modify/hinge.hpp).
glm::vec3 sourceBendDirection(const WarpedSource& warped, int k, const LegChain& leg) {
  const glm::vec3 hip = warped.model(k, leg.chain.upper).translation;
  const glm::vec3 ankle = warped.model(k, leg.chain.end).translation;
  const glm::vec3 line = ankle - hip;
  if (glm::length(line) <= 0.0F) {
    return glm::vec3(0.0F);
  }
  return hingeBendDirection(glm::normalize(line),
                            hingeAxisModel(*leg.knee, warped.model(k, leg.chain.lower).rotation));
}

// Where the chain's end goes at output frame k: the time-warped source's foot; for a detached
// foot, the leaf's place relative to the output's foot joint as the source has it relative to
// its own (the foot is not moved by the chain; `model` is scratch space).
glm::vec3 footTarget(const Skeleton& skeleton, std::span<const Transform> local,
                     const WarpedSource& warped, int k, const LegChain& leg,
                     std::vector<Transform>& model) {
  const glm::vec3 sourceEnd = warped.model(k, leg.chain.end).translation;
  if (leg.detached_foot < 0) {
    return sourceEnd;
  }
  ancestorsToModel(skeleton, local, leg.detached_foot, model);
  return model[leg.detached_foot].translation + sourceEnd -
         warped.model(k, leg.detached_foot).translation;
}

} // namespace

std::vector<LegChain> legChains(const HumanoidMapping& mapping, const Skeleton& skeleton,
                                const std::vector<HingeLimit>& limits) {
  std::vector<LegChain> legs;
  for (const LegRoles& roles : kLegRoles) {
    LegChain leg{
        roles.side,
        {mapping.joint(roles.upper), mapping.joint(roles.lower), mapping.joint(roles.foot)},
        mapping.joint(roles.toes),
        std::nullopt,
        -1,
        glm::pi<float>()};
    for (const HingeLimit& hinge : limits) {
      if (hinge.role == roles.lower && hinge.chain.upper == leg.chain.upper &&
          hinge.chain.lower == leg.chain.lower &&
          (hinge.chain.end == leg.chain.end || hinge.detached_end == leg.chain.end)) {
        leg.chain = hinge.chain;
        leg.detached_foot = hinge.detached_end;
        leg.knee = hinge.axis;
        leg.fold_limit_rad = hinge.axis.max_flexion_rad;
        // A foot kept out of the floor or on its footprint may fold the knee as far as it
        // must (the pelvis rises first where it can); only straightening is limited.
        leg.knee->max_flexion_rad = glm::pi<float>();
      }
    }
    if (!isChain(skeleton, leg.chain)) {
      continue;
    }
    if (leg.toes >= skeleton.size()) {
      leg.toes = -1;
    }
    legs.push_back(leg);
  }
  return legs;
}

std::vector<int> warpedSourceJoints(const std::vector<LegChain>& legs) {
  std::vector<int> joints;
  for (const LegChain& leg : legs) {
    joints.insert(joints.end(),
                  {leg.chain.upper, leg.chain.lower, leg.chain.end, leg.toes, leg.detached_foot});
  }
  return joints;
}

std::vector<LockedContact> planContacts(const Segmentation& segmentation,
                                        const std::vector<LegChain>& legs, const Clip& source,
                                        const TimeWarp& warp) {
  std::vector<LockedContact> locked;
  for (const FootContact& contact : segmentation.contacts) {
    LockedContact entry{contact, -1, {}, {}};
    const auto leg = std::find_if(legs.begin(), legs.end(),
                                  [&](const LegChain& l) { return l.side == contact.side; });
    if (leg == legs.end()) {
      entry.not_held = "the rig maps no leg chain (upperLeg, lowerLeg, foot) on this side";
    } else if (contact.start_frame < 0 || contact.end_frame < contact.start_frame ||
               contact.end_frame >= source.frameCount()) {
      entry.not_held =
          "frames outside the source clip (0.." + std::to_string(source.frameCount() - 1) + ")";
    } else {
      entry.output = outputFramesOf(contact.start_frame, contact.end_frame, warp);
      if (entry.output.empty()) {
        entry.not_held = "no output frame shows this contact";
      } else {
        entry.leg = static_cast<int>(leg - legs.begin());
      }
    }
    locked.push_back(entry);
  }
  return locked;
}

void lockFeet(Clip& output, const Clip& source, const WarpedSource& warped,
              const HumanoidMapping& mapping, const std::vector<LegChain>& legs,
              const std::vector<LockedContact>& locked, int blend_frames, bool loop,
              const glm::vec3& loop_shift) {
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  const int hips = mapping.joint(Role::hips);
  const std::vector<Floors> floors = sourceFloors(source, warped, legs, up);
  std::vector<JointSubset> footAndToes;
  for (const LegChain& leg : legs) {
    const std::vector<int> joints = {leg.chain.end, leg.toes};
    footAndToes.emplace_back(output.skeleton, joints);
  }
  const int joints = output.jointCount();
  std::vector<Transform> model;
  for (int k = 0; k < output.frameCount(); ++k) {
    const std::span<Transform> local(output.frames.data() + static_cast<size_t>(k) * joints,
                                     static_cast<size_t>(joints));
    std::vector<float> weight(legs.size(), 0.0F);
    for (size_t i = 0; i < legs.size(); ++i) {
      if (legs[i].detached_foot >= 0) {
        weight[i] = 1.0F; // held to its foot throughout
      }
    }
    std::vector<glm::vec3> shift(legs.size(), glm::vec3(0.0F)); // of the strongest hold
    const auto hold = [&](int leg, float w, const glm::vec3& footprint) {
      if (w > weight[leg]) {
        weight[leg] = w;
        shift[leg] = footprint;
      }
    };
    for (const LockedContact& c : locked) {
      if (c.leg < 0) {
        continue;
      }
      hold(c.leg, holdWeight(k, c.output, blend_frames), c.footprint_shift);
      if (loop) {
        // The last output frame is the first: a hold near one end reaches round the seam.
        const int cycle = output.frameCount() - 1;
        hold(c.leg, holdWeight(k + cycle, c.output, blend_frames), c.footprint_shift - loop_shift);
        hold(c.leg, holdWeight(k - cycle, c.output, blend_frames), c.footprint_shift + loop_shift);
      }
    }

    std::vector<glm::vec3> targets(legs.size());
    for (size_t i = 0; i < legs.size(); ++i) {
      targets[i] = footTarget(output.skeleton, local, warped, k, legs[i], model) + shift[i];
    }
    float drop = 0.0F;
    for (size_t i = 0; i < legs.size(); ++i) {
      if (weight[i] > 0.0F) {
        ancestorsToModel(output.skeleton, local, legs[i].chain.end, model);
        const float sourceDistance = glm::length(warped.model(k, legs[i].chain.end).translation -
                                                 warped.model(k, legs[i].chain.upper).translation);
        drop = std::max(drop,
                        weight[i] * loweringNeeded(model, legs[i], targets[i], up, sourceDistance));
      }
    }
    if (drop <= 0.0F) { // no leg too short: no leg folded too deep either
      for (size_t i = 0; i < legs.size(); ++i) {
        if (weight[i] > 0.0F) {
          ancestorsToModel(output.skeleton, local, legs[i].chain.end, model);
          drop = std::min(drop, -weight[i] * raisingNeeded(model, legs[i], targets[i], up));
        }
      }
    }
    if (drop != 0.0F && hips >= 0 && hips < joints) {
      lowerHips(output.skeleton, local, hips, drop, up);
    }

    for (size_t i = 0; i < legs.size(); ++i) {
      if (weight[i] <= 0.0F) {
        continue;
      }
      const LegChain& leg = legs[i];
      const Transform& sourceFoot = warped.model(k, leg.chain.end);
      ChainGoal goal{targets[i], std::nullopt, weight[i], std::nullopt, std::nullopt};
      const bool ownsToes = leg.toes >= 0 && leg.detached_foot < 0;
      if (ownsToes) {
        goal.end_rotation = sourceFoot.rotation;
      }
      if (leg.knee) {
        goal.hinge = leg.knee;
        goal.pole_direction = sourceBendDirection(warped, k, leg);
      }
      reachWithChain(output.skeleton, local, leg.chain, goal);
      if (ownsToes) {
        local[leg.toes].rotation = glm::normalize(glm::slerp(
            local[leg.toes].rotation,
            alignHemisphere(warped.local(k, leg.toes).rotation, local[leg.toes].rotation),
            weight[i]));
      }
    }
    for (size_t i = 0; i < legs.size(); ++i) {
      keepAboveFloor(output.skeleton, local, legs[i], footAndToes[i], floors[i], up, model);
    }
  }
  // Only leg rotations changed (the hips only move): re-align just those tracks.
  std::vector<int> changed;
  for (const LegChain& leg : legs) {
    changed.insert(changed.end(), {leg.chain.upper, leg.chain.lower, leg.chain.end, leg.toes});
  }
  output.makeHemisphereContinuous(changed);
}

} // namespace emotionize
