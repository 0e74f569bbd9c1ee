#include "modify/effector_targets.hpp"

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

double roundTo(double value, double step) {
  return std::round(value / step) * step;
}

} // namespace

nlohmann::ordered_json holdEffectorTargets(Clip& output, const Clip& source, const TimeWarp& warp,
                                           const WarpedSource& warped,
                                           const HumanoidMapping& mapping,
                                           const std::vector<EffectorTarget>& targets,
                                           int blend_frames) {
  nlohmann::ordered_json report = nlohmann::ordered_json::array();
  std::vector<int> changed; // joints whose rotations a hold turned
  for (const EffectorTarget& target : targets) {
    nlohmann::ordered_json entry;
    entry["effector"] = std::string(roleName(target.effector));
    entry["source_time_s"] = target.source_time_s;
    const std::optional<IkChain> chain = chainEndingAt(target.effector, mapping);
    const double sourceFrame = (target.source_time_s - source.start_time_s) * source.fps;
    if (!chain) {
      entry["skipped"] = "no two-bone chain ends at this role (effector targets take leftHand, "
                         "rightHand, leftFoot, rightFoot)";
    } else if (!isChain(output.skeleton, *chain)) {
      entry["skipped"] = "the rig does not map the chain to this effector";
    } else if (!(sourceFrame >= -1e-6 && sourceFrame <= source.frameCount() - 1 + 1e-6)) {
      entry["skipped"] = "time outside the source clip (" + std::to_string(source.start_time_s) +
                         " to " + std::to_string(source.timeOf(source.frameCount() - 1)) + " s)";
    } else if (!target.position && !target.orientation) {
      entry["skipped"] = "neither position nor orientation is to be held";
    }
    if (entry.contains("skipped") || warp.source_frame.empty()) {
      report.push_back(entry);
      continue;
    }

    std::vector<Transform> sourcePose;
    std::vector<Transform> sourceModel;
    sampleLocalPose(source, sourceFrame, sourcePose);
    localToModel(source.skeleton, sourcePose, sourceModel);
    const Transform goal = sourceModel[chain->end];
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
      const Transform& reference = k == held ? goal : warped.model(k, chain->end);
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
    entry["output_frame"] = held;
    entry["output_time_s"] = output.timeOf(held);
    entry["position_error_cm"] = {{"before", roundTo(positionBefore, 0.001)},
                                  {"after", roundTo(positionAfter, 0.001)}};
    entry["orientation_error_deg"] = {{"before", roundTo(orientationBefore, 0.001)},
                                      {"after", roundTo(orientationAfter, 0.001)}};
    report.push_back(entry);
  }
  output.makeHemisphereContinuous(changed);
  return report;
}

} // namespace emotionize
