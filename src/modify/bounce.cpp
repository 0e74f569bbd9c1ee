#include "modify/bounce.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "core/pose.hpp"
#include "emotion/amplitude.hpp"
#include "mapping/vertical_axis.hpp"
#include "modify/period_factor.hpp"
#include "modify/period_pivot.hpp"
#include "segment/signal_filter.hpp"

namespace emotionize {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Leg {
  Side side = Side::left;
  int hip = -1;   // the thigh joint
  int ankle = -1; // the foot joint
  double thigh_m = 0.0;
  double shin_m = 0.0;
};

// The hip-to-ankle distance of a knee flexed by `flexion` radians (0: straight).
double hipToAnkle(const Leg& leg, double flexion) {
  const double a = leg.thigh_m;
  const double b = leg.shin_m;
  return std::sqrt(std::max(a * a + b * b + 2.0 * a * b * std::cos(flexion), 0.0));
}

// The knee flexion (radians) at hip-to-ankle distance `distance`.
double flexionAt(const Leg& leg, double distance) {
  const double a = leg.thigh_m;
  const double b = leg.shin_m;
  return std::acos(std::clamp((distance * distance - a * a - b * b) / (2.0 * a * b), -1.0, 1.0));
}

std::vector<Leg> mappedLegs(const HumanoidMapping& mapping, const Clip& clip) {
  std::vector<Leg> legs;
  const auto add = [&](Side side, Role thigh, Role shin, Role foot) {
    const int a = mapping.joint(thigh);
    const int b = mapping.joint(shin);
    const int c = mapping.joint(foot);
    if (a < 0 || b < 0 || c < 0 || std::max({a, b, c}) >= clip.jointCount()) {
      return;
    }
    const std::vector<Transform> model = modelPose(clip, 0);
    legs.push_back({side, a, c, glm::distance(model[a].translation, model[b].translation),
                    glm::distance(model[b].translation, model[c].translation)});
  };
  add(Side::left, Role::leftUpperLeg, Role::leftLowerLeg, Role::leftFoot);
  add(Side::right, Role::rightUpperLeg, Role::rightLowerLeg, Role::rightFoot);
  return legs;
}

// Per frame, whether the leg's foot is planted.
std::vector<bool> plantedFrames(const Segmentation& segmentation, Side side, int frames) {
  std::vector<bool> planted(static_cast<size_t>(frames), false);
  for (const FootContact& contact : segmentation.contacts) {
    if (contact.side == side) {
      for (int k = std::max(contact.start_frame, 0); k <= std::min(contact.end_frame, frames - 1);
           ++k) {
        planted[k] = true;
      }
    }
  }
  return planted;
}

// The share of the asked height change `change` (metres along up, per frame) the planted legs
// can follow (bounce.hpp), eased: each frame's share is first taken as the smallest within the
// smoothing kernel's radius, then smoothed, so it is never larger than the raw one and the
// bounded change stays smooth where the asked one is. A loop's shares wrap round the seam.
std::vector<double> reachableShare(const Clip& clip, const HumanoidMapping& mapping,
                                   const Segmentation& segmentation, const glm::vec3& up,
                                   const std::vector<double>& change) {
  const int frames = clip.frameCount();
  std::vector<double> share(static_cast<size_t>(frames), 1.0);
  std::vector<std::vector<Transform>> poses;
  for (int k = 0; k < frames; ++k) {
    poses.push_back(modelPose(clip, k));
  }
  for (const Leg& leg : mappedLegs(mapping, clip)) {
    const std::vector<bool> planted = plantedFrames(segmentation, leg.side, frames);
    double longest = 0.0;
    double shortestPlanted = std::numeric_limits<double>::infinity();
    for (int k = 0; k < frames; ++k) {
      const double d =
          glm::distance(poses[k][leg.hip].translation, poses[k][leg.ankle].translation);
      longest = std::max(longest, d);
      if (planted[k]) {
        shortestPlanted = std::min(shortestPlanted, d);
      }
    }
    const double reach = std::max(kMaxLegReach * (leg.thigh_m + leg.shin_m), longest);
    const double shortest =
        hipToAnkle(leg, std::min(flexionAt(leg, shortestPlanted) + kMaxExtraKneeFold, kPi));
    for (int k = 0; k < frames; ++k) {
      if (!planted[k] || change[k] == 0.0) {
        continue;
      }
      // The hip moves by c along up; the ankle stays: |D + c up| between the two distances.
      const glm::dvec3 d(poses[k][leg.hip].translation - poses[k][leg.ankle].translation);
      const double along = glm::dot(d, glm::dvec3(up));
      const double across2 = std::max(glm::dot(d, d) - along * along, 0.0);
      const double distance = change[k] > 0.0 ? reach : shortest;
      const double allowed = std::sqrt(std::max(distance * distance - across2, 0.0)) - along;
      share[k] = std::min(share[k], std::clamp(allowed / change[k], 0.0, 1.0));
    }
  }
  const double sigma = kReachEaseSeconds * clip.fps / 3.0;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  // A loop's frames continue round the seam (its last frame repeats the first).
  const bool loop = segmentation.loops && frames > 1;
  const auto at = [&](int k) {
    if (loop) {
      const int cycle = frames - 1;
      return share[static_cast<size_t>(((k % cycle) + cycle) % cycle)];
    }
    return share[static_cast<size_t>(std::clamp(k, 0, frames - 1))];
  };
  const int pad = 2 * radius;
  std::vector<glm::vec3> smallest;
  for (int k = -pad; k < frames + pad; ++k) {
    double least = 1.0;
    for (int j = k - radius; j <= k + radius; ++j) {
      least = std::min(least, at(j));
    }
    smallest.emplace_back(static_cast<float>(least), 0.0F, 0.0F);
  }
  const std::vector<glm::vec3> eased = gaussianSmooth(smallest, sigma);
  std::vector<double> out;
  for (int k = 0; k < frames; ++k) {
    out.push_back(std::clamp(static_cast<double>(eased[k + pad].x), 0.0, 1.0));
  }
  return out;
}

} // namespace

void scaleBounce(Clip& clip, const HumanoidMapping& mapping, const Segmentation& segmentation,
                 double factor) {
  const int hips = mapping.joint(Role::hips);
  const int frames = clip.frameCount();
  if (hips < 0 || hips >= clip.jointCount() || frames == 0 || factor == 1.0 ||
      segmentation.periods.empty()) {
    return;
  }
  const std::vector<Period>& periods = segmentation.periods;
  const bool loop = segmentation.loops;
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  std::vector<Transform> parents(static_cast<size_t>(frames));
  std::vector<double> height(static_cast<size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    const int parent = clip.skeleton.parents[hips];
    parents[k] = parent >= 0 ? modelPose(clip, k)[parent] : Transform{};
    height[k] = glm::dot(parents[k].apply(clip.local(k, hips).translation), up);
  }
  // A loop is scaled closed (as the rotations are): the change is computed on heights whose end
  // meets their start and added to the real ones, so the seam stays the source's.
  if (loop && frames > 1) {
    const double seam = height.front() - height.back();
    for (int k = 0; k < frames; ++k) {
      height[k] += seam * k / (frames - 1);
    }
  }
  // Scaling a period about its own mean scales its measured amplitude by exactly `factor`.
  std::vector<double> means;
  std::vector<double> target;
  for (const Period& period : periods) {
    const auto track = std::span<const double>(height).subspan(
        period.start_frame, period.end_frame - period.start_frame + 1);
    means.push_back(pathWeightedMean(track).mean);
    target.push_back(factor * scalarAmplitude(track));
  }
  std::vector<double> steps;
  for (size_t k = 0; k + 1 < height.size(); ++k) {
    steps.push_back(std::abs(height[k + 1] - height[k]));
  }
  const std::vector<PivotBlend> blend = pathPivotBlend(periods, steps, loop);
  std::vector<double> pivot(height.size());
  for (int k = 0; k < frames; ++k) {
    const PivotBlend& b = blend[k];
    pivot[k] = means[b.period_a] + b.weight * (means[b.period_b] - means[b.period_a]);
  }
  std::vector<double> scaled;
  const std::vector<double> g =
      solvePeriodFactors(blend, static_cast<int>(periods.size()), factor, target,
                         [&](int p, const std::vector<double>& perFrame) {
                           scaled.clear();
                           for (int k = periods[p].start_frame; k <= periods[p].end_frame; ++k) {
                             scaled.push_back(pivot[k] + perFrame[k] * (height[k] - pivot[k]));
                           }
                           return scalarAmplitude(scaled);
                         });
  const std::vector<double> perFrame = frameFactors(blend, g);
  std::vector<double> change(height.size());
  for (int k = 0; k < frames; ++k) {
    change[k] = (perFrame[k] - 1.0) * (height[k] - pivot[k]);
  }
  const std::vector<double> share = reachableShare(clip, mapping, segmentation, up, change);
  for (int k = 0; k < frames; ++k) {
    const auto bounded = static_cast<float>(share[k] * change[k]);
    // The model-space shift along up, expressed in the parent's space.
    const glm::vec3 local = glm::inverse(parents[k].rotation) * (bounded * up) / parents[k].scale;
    clip.local(k, hips).translation += local;
  }
}

} // namespace emotionize
