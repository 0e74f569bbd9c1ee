#include "analysis/perceptual_change.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "analysis/perceptual_scales.hpp"
#include "core/pose.hpp"
#include "emotion/amplitude.hpp"
#include "emotion/body_frame.hpp"
#include "segment/effector_signals.hpp"

namespace emotionize {
namespace {

// The length along the bones from a foot to the head (shin, thigh, and the spine chain from the
// hips to the head) of a 1.7 m body: the ankle's height and the top of the head are not on
// bones, so about 0.88 of the height (the sample walk: 1.53 m of 1.74 m).
constexpr double kReferenceBoneHeightM = 1.5;
constexpr double kGridHz = 30.0;
constexpr Role kLimbs[] = {Role::leftUpperArm,  Role::leftLowerArm, Role::rightUpperArm,
                           Role::rightLowerArm, Role::leftUpperLeg, Role::leftLowerLeg,
                           Role::rightUpperLeg, Role::rightLowerLeg};
constexpr Role kEffectors[] = {Role::leftHand, Role::rightHand, Role::leftFoot, Role::rightFoot};

double logOrZero(double value) {
  return value > 1e-12 ? std::log(value) : 0.0;
}

double mean(const std::vector<double>& values) {
  if (values.empty()) {
    return 0.0;
  }
  double sum = 0.0;
  for (const double v : values) {
    sum += v;
  }
  return sum / static_cast<double>(values.size());
}

void set(FeatureVector& v, Feature f, double value) {
  v[static_cast<size_t>(f)] = value;
}

// Frames between grid samples: about 1/30 s whatever the clip's rate.
int gridStep(const Clip& clip) {
  return std::max(1, static_cast<int>(std::lround(clip.fps / kGridHz)));
}

double meanLimbAngularSpeed(const Clip& clip, const HumanoidMapping& mapping, int step) {
  const double dt = step / clip.fps;
  std::vector<double> speeds;
  for (const Role role : kLimbs) {
    const int joint = mapping.joint(role);
    if (joint < 0) {
      continue;
    }
    for (int k = step; k < clip.frameCount(); k += step) {
      // atan2 of the relative rotation's parts, not acos of a dot near 1: small steps keep
      // their precision, so two rigs of one motion agree.
      const glm::dquat relative = glm::inverse(glm::dquat(clip.local(k - step, joint).rotation)) *
                                  glm::dquat(clip.local(k, joint).rotation);
      const double sine = glm::length(glm::dvec3(relative.x, relative.y, relative.z));
      speeds.push_back(2.0 * std::atan2(sine, std::abs(relative.w)) / dt);
    }
  }
  return mean(speeds);
}

double categoryRange(const Clip& clip, const HumanoidMapping& mapping, RangeCategory category) {
  std::vector<double> amplitudes;
  std::vector<glm::quat> track(static_cast<size_t>(clip.frameCount()));
  for (const RoleInfo& info : roleTable()) {
    const int joint = mapping.joint(info.role);
    if (info.category != category || info.role == Role::hips || joint < 0) {
      continue;
    }
    for (int k = 0; k < clip.frameCount(); ++k) {
      track[static_cast<size_t>(k)] = clip.local(k, joint).rotation;
    }
    amplitudes.push_back(rotationAmplitudeDeg(track));
  }
  return mean(amplitudes);
}

// The foot-to-head length along the bones, at the first frame; 0 when a role is missing. Unlike
// the mapper's height (measured in the rest pose, which may be mid-stride), no pose changes it.
double boneHeight(const Clip& clip, const HumanoidMapping& mapping) {
  // In model space: a file's units may be a scale on an ancestor (FBX in centimetres).
  const std::vector<Transform> model = modelPose(clip, 0);
  const auto bone = [&](int joint) {
    return static_cast<double>(
        glm::distance(model[joint].translation, model[clip.skeleton.parents[joint]].translation));
  };
  const int hips = mapping.joint(Role::hips);
  const int head = mapping.joint(Role::head);
  double leg = 0.0;
  for (const auto& [lower, foot] : {std::pair{Role::leftLowerLeg, Role::leftFoot},
                                    std::pair{Role::rightLowerLeg, Role::rightFoot}}) {
    if (mapping.joint(lower) >= 0 && mapping.joint(foot) >= 0) {
      leg = std::max(leg, bone(mapping.joint(lower)) + bone(mapping.joint(foot)));
    }
  }
  if (hips < 0 || head < 0 || leg <= 0.0) {
    return 0.0;
  }
  double spine = 0.0;
  int j = head;
  for (; j >= 0 && j != hips; j = clip.skeleton.parents[j]) {
    spine += bone(j);
  }
  return j == hips ? leg + spine : 0.0;
}

int firstMapped(const HumanoidMapping& mapping, std::initializer_list<Role> roles) {
  for (const Role role : roles) {
    if (mapping.has(role)) {
      return mapping.joint(role);
    }
  }
  return -1;
}

// The speeds and acceleration magnitudes of the effectors' body-space paths sampled every
// `step` frames, pooled: a still foot adds values near zero whichever rig it is on, where its own
// p95 / mean would be a ratio of float noise.
struct EffectorSamples {
  std::vector<double> speed;
  std::vector<double> acceleration;

  void add(const std::vector<glm::vec3>& path, int step, double dt) {
    for (size_t k = static_cast<size_t>(step); k < path.size(); k += static_cast<size_t>(step)) {
      speed.push_back(glm::distance(path[k], path[k - step]) / dt);
      if (k + static_cast<size_t>(step) < path.size()) {
        acceleration.push_back(glm::length(path[k + step] - 2.0F * path[k] + path[k - step]) /
                               (dt * dt));
      }
    }
  }

  // p95 / mean of the accelerations, 0 without motion.
  [[nodiscard]] double peakiness() const {
    const double meanAcceleration = mean(acceleration);
    if (meanAcceleration <= 1e-9) {
      return 0.0;
    }
    std::vector<double> sorted = acceleration;
    std::sort(sorted.begin(), sorted.end());
    return sorted[static_cast<size_t>(0.95 * static_cast<double>(sorted.size() - 1))] /
           meanAcceleration;
  }

  // SD / mean of the speeds, 0 without motion.
  [[nodiscard]] double variation() const {
    const double meanSpeed = mean(speed);
    if (meanSpeed <= 1e-9) {
      return 0.0;
    }
    double squares = 0.0;
    for (const double v : speed) {
      squares += (v - meanSpeed) * (v - meanSpeed);
    }
    return std::sqrt(squares / static_cast<double>(speed.size())) / meanSpeed;
  }
};

} // namespace

const std::array<FeatureInfo, kFeatureCount>& featureTable() {
  static const std::array<FeatureInfo, kFeatureCount> table = {{
      {Feature::tempo, "tempo", "log ratio", std::log(1.05)},
      {Feature::range_A, "range_A", "log ratio", std::log(1.05)},
      {Feature::range_B, "range_B", "log ratio", std::log(1.05)},
      {Feature::range_C, "range_C", "log ratio", std::log(1.05)},
      {Feature::head_pitch, "head_pitch", "degrees", 2.0},
      {Feature::trunk_flexion, "trunk_flexion", "degrees", 2.0},
      {Feature::shoulder_height, "shoulder_height", "metres", 0.01},
      {Feature::hand_distance, "hand_distance", "metres", 0.01},
      {Feature::peakiness, "peakiness", "log ratio", std::log(1.05)},
      {Feature::speed_variation, "speed_variation", "log ratio", std::log(1.05)},
  }};
  return table;
}

FeatureVector describeMotion(const Clip& clip, const HumanoidMapping& mapping) {
  FeatureVector out{};
  if (clip.frameCount() < 3) {
    return out;
  }
  const int step = gridStep(clip);
  const double dt = step / clip.fps;
  const double bones = boneHeight(clip, mapping);
  const double lengthScale = bones > 1e-3 ? kReferenceBoneHeightM / bones : 1.0;

  set(out, Feature::tempo, logOrZero(meanLimbAngularSpeed(clip, mapping, step)));
  set(out, Feature::range_A, logOrZero(categoryRange(clip, mapping, RangeCategory::A)));
  set(out, Feature::range_B, logOrZero(categoryRange(clip, mapping, RangeCategory::B)));
  set(out, Feature::range_C, logOrZero(categoryRange(clip, mapping, RangeCategory::C)));

  const int hips = mapping.joint(Role::hips);
  const int head = mapping.joint(Role::head);
  const int neck = firstMapped(mapping, {Role::neck, Role::head});
  const int chest = firstMapped(mapping, {Role::upperChest, Role::chest, Role::spine});
  std::vector<int> joints;
  for (const int j : {hips, head, neck, chest, mapping.joint(Role::leftUpperArm),
                      mapping.joint(Role::rightUpperArm)}) {
    if (j >= 0) {
      joints.push_back(j);
    }
  }
  std::vector<int> effectors;
  for (const Role role : kEffectors) {
    if (const int j = mapping.joint(role); j >= 0) {
      effectors.push_back(j);
      for (const int needed : bodyTrackJoints(mapping, j)) {
        joints.push_back(needed);
      }
    }
  }
  const ModelTracks tracks = computeModelTracks(clip, joints);
  const std::vector<FrameAxes> axes = characterAxesOverTime(clip, mapping);

  std::vector<double> headPitch;
  std::vector<double> trunkPitch;
  std::vector<double> shoulderHeight;
  std::vector<double> handDistance;
  const glm::vec3 headAxis = head >= 0 ? headAxisLocal(clip, head) : glm::vec3(0.0F);
  for (int k = 0; k < clip.frameCount(); ++k) {
    if (head >= 0) {
      headPitch.push_back(tiltDeg(modelRotation(clip, k, head) * headAxis, axes[k]).x);
    }
    if (hips >= 0 && neck >= 0 && neck != hips) {
      const glm::vec3 trunk = tracks.at(k, neck) - tracks.at(k, hips);
      trunkPitch.push_back(tiltDeg(trunk, axes[k]).x);
      const float trunkLength = glm::length(trunk);
      for (const Role arm : {Role::leftUpperArm, Role::rightUpperArm}) {
        if (mapping.has(arm) && trunkLength > 1e-6F) {
          const glm::vec3 shoulder = tracks.at(k, mapping.joint(arm)) - tracks.at(k, neck);
          shoulderHeight.push_back(glm::dot(shoulder, trunk / trunkLength) * lengthScale);
        }
      }
    }
    if (chest >= 0) {
      for (const Role hand : {Role::leftHand, Role::rightHand}) {
        if (mapping.has(hand)) {
          handDistance.push_back(
              glm::distance(tracks.at(k, mapping.joint(hand)), tracks.at(k, chest)) * lengthScale);
        }
      }
    }
  }
  set(out, Feature::head_pitch, mean(headPitch));
  set(out, Feature::trunk_flexion, mean(trunkPitch));
  set(out, Feature::shoulder_height, mean(shoulderHeight));
  set(out, Feature::hand_distance, mean(handDistance));

  // Each effector's log ratios weighted by its mean speed: a still foot, whose ratios are float
  // noise, counts for nothing whichever rig it is on.
  double weight = 0.0;
  double peakiness = 0.0;
  double variation = 0.0;
  for (const int effector : effectors) {
    std::vector<glm::vec3> path = bodyTrack(tracks, mapping, effector);
    for (glm::vec3& p : path) {
      p *= static_cast<float>(lengthScale);
    }
    EffectorSamples samples;
    samples.add(path, step, dt);
    const double w = mean(samples.speed);
    weight += w;
    peakiness += w * logOrZero(samples.peakiness());
    variation += w * logOrZero(samples.variation());
  }
  set(out, Feature::peakiness, weight > 1e-9 ? peakiness / weight : 0.0);
  set(out, Feature::speed_variation, weight > 1e-9 ? variation / weight : 0.0);
  return out;
}

FeatureVector perceptualChange(const FeatureVector& from, const FeatureVector& to) {
  FeatureVector change{};
  for (size_t i = 0; i < change.size(); ++i) {
    change[i] = to[i] - from[i];
  }
  return change;
}

double featureScale(Feature feature) {
  const auto i = static_cast<size_t>(feature);
  return std::max(kCalibrationChangeSd[i], featureTable()[i].viewer_threshold);
}

FeatureVector scaleChange(const FeatureVector& change) {
  FeatureVector scaled{};
  for (size_t i = 0; i < scaled.size(); ++i) {
    scaled[i] = change[i] / featureScale(static_cast<Feature>(i));
  }
  return scaled;
}

double dot(const FeatureVector& a, const FeatureVector& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    sum += a[i] * b[i];
  }
  return sum;
}

double squaredLength(const FeatureVector& v) {
  return dot(v, v);
}

} // namespace emotionize
