#include "segment/segmenter.hpp"

#include <algorithm>
#include <cmath>

#include "mapping/vertical_axis.hpp"
#include "segment/action_class.hpp"
#include "segment/effector_signals.hpp"
#include "segment/foot_contacts.hpp"
#include "segment/loop.hpp"
#include "segment/period_finder.hpp"
#include "segment/signal_filter.hpp"

namespace emotionize {
namespace {

float pathLength(const std::vector<glm::vec3>& track) {
  float length = 0.0F;
  for (size_t k = 1; k < track.size(); ++k) {
    length += glm::length(track[k] - track[k - 1]);
  }
  return length;
}

// The mapped candidate with the longest smoothed body-space path.
Role chooseEffector(const ModelTracks& tracks, const HumanoidMapping& mapping, double sigma) {
  Role best = Role::rightHand;
  float best_length = -1.0F;
  for (const Role role : effectorCandidates()) {
    if (!mapping.has(role)) {
      continue;
    }
    const float length =
        pathLength(gaussianSmooth(bodyTrack(tracks, mapping, mapping.joint(role)), sigma));
    if (length > best_length) {
      best = role;
      best_length = length;
    }
  }
  return best;
}

std::vector<int> boundaryFrames(const std::vector<double>& seconds, const Clip& clip) {
  std::vector<int> frames;
  for (const double t : seconds) {
    const double frame = std::round((t - clip.start_time_s) * clip.fps);
    if (std::isfinite(frame) && frame > 0.0 && frame < clip.frameCount() - 1) {
      frames.push_back(static_cast<int>(frame));
    }
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

// Every joint the segmentation reads: the effector candidates (and a chosen main effector) in
// body space, the body centre and the feet.
std::vector<int> segmentationJoints(const HumanoidMapping& mapping, const SegmentOptions& options) {
  std::vector<int> joints = bodyCentreJoints(mapping);
  if (options.main_effector) {
    joints.push_back(mapping.joint(*options.main_effector));
  }
  for (const Role role : effectorCandidates()) {
    joints.push_back(mapping.joint(role));
  }
  for (const int joint : footContactJoints(mapping)) {
    joints.push_back(joint);
  }
  return joints;
}

} // namespace

const std::vector<Role>& effectorCandidates() {
  static const std::vector<Role> candidates = {Role::rightHand, Role::leftHand, Role::rightFoot,
                                               Role::leftFoot, Role::head};
  return candidates;
}

Segmentation segmentClip(const Clip& clip, const HumanoidMapping& mapping,
                         const SegmentOptions& options) {
  Segmentation result;
  const float height = mapping.frame.height_m > 0.0F ? mapping.frame.height_m : 1.7F;
  const PeriodThresholds thresholds = periodThresholds(height, clip.fps);
  const ModelTracks tracks = computeModelTracks(clip, segmentationJoints(mapping, options));
  const bool override_usable = options.main_effector && mapping.has(*options.main_effector);
  result.main_effector = override_usable
                             ? *options.main_effector
                             : chooseEffector(tracks, mapping, thresholds.smoothing_sigma_frames);
  result.main_effector_joint = mapping.joint(result.main_effector);
  result.loops = measureLoopSeam(clip, mapping).loops;
  if (result.main_effector_joint < 0 || tracks.frame_count == 0) {
    result.periods.push_back({0, std::max(0, tracks.frame_count - 1), PeriodCategory::hold});
    return result;
  }
  const EffectorMotion motion =
      effectorMotion(bodyTrack(tracks, mapping, result.main_effector_joint),
                     bodyCentreTrack(tracks, mapping), clip.fps, thresholds);
  const std::vector<int> boundaries = options.boundaries_s.empty()
                                          ? findBoundaries(motion, thresholds)
                                          : boundaryFrames(options.boundaries_s, clip);
  result.periods = periodsFromBoundaries(boundaries, motion, thresholds);
  result.contacts =
      findFootContacts(tracks, mapping, clip.fps, contactThresholds(height, clip.fps));
  const int hips = mapping.joint(Role::hips);
  result.action = classifyAction(hips >= 0 ? tracks.track(hips) : std::vector<glm::vec3>{},
                                 result.contacts, verticalAxis(mapping.frame.up), height);
  return result;
}

} // namespace emotionize
