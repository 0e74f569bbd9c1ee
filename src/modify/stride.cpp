#include "modify/stride.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/pose.hpp"
#include "modify/chain_ik.hpp"
#include "modify/foot_drift.hpp"
#include "modify/foot_lock.hpp"

namespace emotionize {
namespace {

// A footprint of one foot: source frames and the shift it moved by.
struct Footprint {
  int first = 0;
  int last = 0;
  glm::vec3 shift{0.0F};
};

// The footprints of `side`, in order; for a loop with copies of the last one a cycle before
// the clip and of the first a cycle after it (shifted by the cycle's travel), so the swings
// round the seam ease between the right footprints.
std::vector<Footprint> footprintsOf(Side side, const Segmentation& segmentation,
                                    const StrideShift& shift) {
  std::vector<Footprint> prints;
  for (const FootContact& c : segmentation.contacts) {
    if (c.side == side) {
      prints.push_back({c.start_frame, c.end_frame, footprintShift(shift, c, segmentation.loops)});
    }
  }
  if (segmentation.loops && !prints.empty()) {
    const int cycle = static_cast<int>(shift.per_frame.size()) - 1;
    const glm::vec3 travel = shift.per_frame.back();
    const Footprint before{prints.back().first - cycle, prints.back().last - cycle,
                           prints.back().shift - travel};
    const Footprint after{prints.front().first + cycle, prints.front().last + cycle,
                          prints.front().shift + travel};
    prints.insert(prints.begin(), before);
    prints.push_back(after);
  }
  return prints;
}

// The foot's own shift at frame k: its footprint's in a contact, eased between footprints over
// a swing, the nearest footprint's before the first and after the last.
glm::vec3 footShift(const std::vector<Footprint>& prints, int k) {
  if (prints.empty() || k <= prints.front().last) {
    return prints.empty() ? glm::vec3(0.0F) : prints.front().shift;
  }
  for (size_t i = 1; i < prints.size(); ++i) {
    const Footprint& from = prints[i - 1];
    const Footprint& to = prints[i];
    if (k < to.first) {
      const float t = static_cast<float>(k - from.last) / static_cast<float>(to.first - from.last);
      const float eased = t * t * (3.0F - 2.0F * t);
      return glm::mix(from.shift, to.shift, eased);
    }
    if (k <= to.last) {
      return to.shift;
    }
  }
  return prints.back().shift;
}

} // namespace

StrideShift applyStride(Clip& clip, const HumanoidMapping& mapping,
                        const Segmentation& segmentation, const std::vector<HingeLimit>& hinges,
                        double factor) {
  StrideShift shift;
  const int hips = mapping.joint(Role::hips);
  if (factor == 1.0 || hips < 0 || hips >= clip.jointCount() || clip.frameCount() == 0) {
    return shift;
  }
  int root = hips;
  while (clip.skeleton.parents[root] >= 0) {
    root = clip.skeleton.parents[root];
  }
  const glm::vec3 up = verticalAxis(mapping.frame.up);
  const std::vector<LegChain> legs = legChains(mapping, clip.skeleton, hinges);
  // Where each foot is before the body moves (model space), and where its knee points
  // (modify/hinge.hpp; defined however straight the leg is), which the IK keeps.
  std::vector<std::vector<Transform>> feet(legs.size());
  std::vector<std::vector<std::optional<glm::vec3>>> poles(legs.size());
  std::vector<glm::vec3> hipsTrack;
  std::vector<Transform> model;
  for (int k = 0; k < clip.frameCount(); ++k) {
    const std::span<const Transform> local = framePose(clip, k);
    hipsTrack.push_back(jointModel(clip.skeleton, local, hips).translation);
    for (size_t i = 0; i < legs.size(); ++i) {
      const IkChain& c = legs[i].chain;
      ancestorsToModel(clip.skeleton, local, c.end, model);
      feet[i].push_back(model[c.end]);
      std::optional<glm::vec3> pole;
      const glm::vec3 line = model[c.end].translation - model[c.upper].translation;
      if (legs[i].knee && glm::length(line) > 0.0F) {
        pole = hingeBendDirection(glm::normalize(line),
                                  hingeAxisModel(*legs[i].knee, model[c.lower].rotation));
      }
      poles[i].push_back(pole);
    }
  }
  const auto scale = static_cast<float>(factor - 1.0);
  shift.per_frame.reserve(hipsTrack.size());
  for (int k = 0; k < clip.frameCount(); ++k) {
    const glm::vec3 d = hipsTrack[k] - hipsTrack.front();
    const glm::vec3 offset = scale * (d - glm::dot(d, up) * up);
    clip.local(k, root).translation += offset;
    shift.per_frame.push_back(offset);
  }
  std::vector<int> changed;
  for (size_t i = 0; i < legs.size(); ++i) {
    const LegChain& leg = legs[i];
    const std::vector<Footprint> prints = footprintsOf(leg.side, segmentation, shift);
    if (prints.empty()) {
      continue; // a foot never planted moves with the body
    }
    for (int k = 0; k < clip.frameCount(); ++k) {
      const std::span<Transform> local(clip.frames.data() +
                                           static_cast<size_t>(k) * clip.jointCount(),
                                       static_cast<size_t>(clip.jointCount()));
      const Transform& foot = feet[i][k];
      ChainGoal goal{foot.translation + footShift(prints, k), foot.rotation, 1.0F, poles[i][k],
                     leg.knee};
      (void)reachWithChain(clip.skeleton, local, leg.chain, goal);
    }
    changed.insert(changed.end(), {leg.chain.upper, leg.chain.lower, leg.chain.end});
  }
  clip.makeHemisphereContinuous(changed);
  return shift;
}

glm::vec3 shiftAt(const StrideShift& shift, double frame) {
  if (shift.per_frame.empty()) {
    return glm::vec3(0.0F);
  }
  const auto last = static_cast<long>(shift.per_frame.size()) - 1;
  return shift.per_frame[static_cast<size_t>(std::clamp(std::lround(frame), 0L, last))];
}

glm::vec3 footprintShift(const StrideShift& shift, const FootContact& contact, bool loop) {
  const int last = static_cast<int>(shift.per_frame.size()) - 1;
  if (loop && contact.start_frame <= 0) {
    return shiftAt(shift, 0);
  }
  if (loop && contact.end_frame >= last) {
    return shiftAt(shift, last);
  }
  return shiftAt(shift, (contact.start_frame + contact.end_frame) / 2);
}

} // namespace emotionize
