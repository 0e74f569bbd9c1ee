#include "modify/effector_targets.hpp"

#include <cassert>
#include <cmath>
#include <optional>
#include <string>

#include "core/pose.hpp"
#include "modify/chain_ik.hpp"
#include "modify/hold_window.hpp"

namespace emotionize {
namespace {

std::optional<IkChain> chainEndingAt(Role effector, const HumanoidMapping& mapping) {
  const auto chain = [&](Role upper, Role lower) {
    return IkChain{mapping.joint(upper), mapping.joint(lower), mapping.joint(effector)};
  };
  switch (effector) {
  case Role::leftHand: return chain(Role::leftUpperArm, Role::leftLowerArm);
  case Role::rightHand: return chain(Role::rightUpperArm, Role::rightLowerArm);
  case Role::leftFoot: return chain(Role::leftUpperLeg, Role::leftLowerLeg);
  case Role::rightFoot: return chain(Role::rightUpperLeg, Role::rightLowerLeg);
  default: return std::nullopt;
  }
}

// The output frame whose source frame is closest to `sourceFrame`.
int closestOutputFrame(double sourceFrame, const TimeWarp& warp) {
  const int after = warp.outputFrameAtOrAfter(sourceFrame);
  if (after > 0 && std::abs(warp.source_frame[after - 1] - sourceFrame) <
                       std::abs(warp.source_frame[after] - sourceFrame)) {
    return after - 1;
  }
  return after;
}

std::span<Transform> framePoseOf(Clip& clip, int frame) {
  return {clip.frames.data() + static_cast<size_t>(frame) * clip.jointCount(),
          static_cast<size_t>(clip.jointCount())};
}

} // namespace

std::vector<TargetOutcome> holdEffectorTargets(Clip& output, const Clip& source,
                                               const TimeWarp& warp, const WarpedSource& warped,
                                               const HumanoidMapping& mapping,
                                               const std::vector<EffectorTarget>& targets,
                                               int blend_frames, const StrideShift& stride) {
  assert(warp.outputFrameCount() == output.frameCount());
  std::vector<TargetOutcome> outcomes;
  std::vector<int> changed; // joints whose rotations a hold turned
  for (const EffectorTarget& target : targets) {
    TargetOutcome& outcome = outcomes.emplace_back();
    outcome.effector = target.effector;
    outcome.source_time_s = target.source_time_s;
    const std::optional<IkChain> chain = chainEndingAt(target.effector, mapping);
    const double sourceFrame = (target.source_time_s - source.start_time_s) * source.fps;
    if (!chain) {
      outcome.skipped = "no two-bone chain ends at this role (effector targets take leftHand, "
                        "rightHand, leftFoot, rightFoot)";
    } else if (!isChain(output.skeleton, *chain)) {
      outcome.skipped = "the rig does not map the chain to this effector";
    } else if (!(sourceFrame >= -1e-6 && sourceFrame <= source.frameCount() - 1 + 1e-6)) {
      outcome.skipped = "time outside the source clip (" + std::to_string(source.start_time_s) +
                        " to " + std::to_string(source.timeOf(source.frameCount() - 1)) + " s)";
    } else if (!target.position && !target.orientation) {
      outcome.skipped = "neither position nor orientation is to be held";
    }
    if (outcome.skipped) {
      continue;
    }

    std::vector<Transform> sourcePose;
    std::vector<Transform> sourceModel;
    sampleLocalPose(source, sourceFrame, sourcePose);
    localToModel(source.skeleton, sourcePose, sourceModel);
    const glm::vec3 moved = shiftAt(stride, sourceFrame);
    Transform goal = sourceModel[chain->end];
    goal.translation += moved;
    const int held = closestOutputFrame(sourceFrame, warp);
    const auto errors = [&](const Clip& clip) {
      const Transform end = modelPose(clip, held)[chain->end];
      return std::pair{glm::length(end.translation - goal.translation) * 100.0,
                       glm::degrees(angleBetween(end.rotation, goal.rotation))};
    };
    const auto [positionBefore, orientationBefore] = errors(output);

    changed.insert(changed.end(), {chain->upper, chain->lower, chain->end});
    const OutputInterval instant{held, held};
    for (int k = std::max(0, held - blend_frames);
         k <= std::min(output.frameCount() - 1, held + blend_frames); ++k) {
      Transform reference = goal;
      if (k != held) {
        reference = warped.model(k, chain->end);
        reference.translation += moved;
      }
      const std::span<Transform> local = framePoseOf(output, k);
      const float weight = holdWeight(k, instant, blend_frames);
      if (target.position) {
        ChainGoal chainGoal{reference.translation, std::nullopt, weight, std::nullopt,
                            std::nullopt};
        if (target.orientation) {
          chainGoal.end_rotation = reference.rotation;
        }
        reachWithChain(output.skeleton, local, *chain, chainGoal);
      } else {
        // Orientation only: turn the end joint alone.
        std::vector<Transform> model;
        localToModel(output.skeleton, local, model);
        const glm::quat parent = model[output.skeleton.parents[chain->end]].rotation;
        const glm::quat wanted = glm::normalize(glm::inverse(parent) * reference.rotation);
        local[chain->end].rotation =
            glm::normalize(glm::slerp(local[chain->end].rotation,
                                      alignHemisphere(wanted, local[chain->end].rotation), weight));
      }
    }
    const auto [positionAfter, orientationAfter] = errors(output);
    outcome.held =
        HeldTarget{held, output.timeOf(held),
                   HoldErrors{positionBefore, positionAfter, orientationBefore, orientationAfter}};
  }
  output.makeHemisphereContinuous(changed);
  return outcomes;
}

} // namespace emotionize
