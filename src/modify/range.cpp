#include "modify/range.hpp"

#include <cmath>

#include "modify/period_pivot.hpp"

namespace emotionize {
namespace {

glm::quat pivotAt(const std::vector<glm::quat>& means, const PivotBlend& blend) {
  if (blend.period_a == blend.period_b || blend.weight == 0.0F) {
    return means[blend.period_a];
  }
  return glm::normalize(glm::slerp(means[blend.period_a],
                                   alignHemisphere(means[blend.period_b], means[blend.period_a]),
                                   blend.weight));
}

void scaleJoint(Clip& clip, int joint, const std::vector<Period>& periods,
                const std::vector<PivotBlend>& blend, double factor) {
  std::vector<glm::quat> means;
  means.reserve(periods.size());
  std::vector<glm::quat> samples;
  for (const Period& period : periods) {
    samples.clear();
    for (int k = period.start_frame; k <= period.end_frame; ++k) {
      samples.push_back(clip.local(k, joint).rotation);
    }
    means.push_back(meanRotation(samples));
  }
  for (int k = 0; k < clip.frameCount(); ++k) {
    glm::quat& rotation = clip.local(k, joint).rotation;
    rotation = scaleRotationAbout(rotation, pivotAt(means, blend[k]), factor);
  }
}

// The hips' parent chain in model space at one frame (identity for a root).
Transform parentModel(const Clip& clip, int frame, int joint) {
  Transform model;
  for (int j = clip.skeleton.parents[joint]; j >= 0; j = clip.skeleton.parents[j]) {
    model = clip.local(frame, j) * model;
  }
  return model;
}

void scaleBounce(Clip& clip, int hips, const glm::vec3& up, const std::vector<Period>& periods,
                 const std::vector<PivotBlend>& blend, double factor) {
  std::vector<Transform> parents(static_cast<size_t>(clip.frameCount()));
  std::vector<double> height(static_cast<size_t>(clip.frameCount()));
  for (int k = 0; k < clip.frameCount(); ++k) {
    parents[k] = parentModel(clip, k, hips);
    height[k] = glm::dot(parents[k].apply(clip.local(k, hips).translation), up);
  }
  std::vector<double> means;
  for (const Period& period : periods) {
    double sum = 0.0;
    for (int k = period.start_frame; k <= period.end_frame; ++k) {
      sum += height[k];
    }
    means.push_back(sum / (period.end_frame - period.start_frame + 1));
  }
  for (int k = 0; k < clip.frameCount(); ++k) {
    const PivotBlend& b = blend[k];
    const double pivot = means[b.period_a] + b.weight * (means[b.period_b] - means[b.period_a]);
    const auto change = static_cast<float>((factor - 1.0) * (height[k] - pivot));
    // The model-space shift along up, expressed in the parent's space.
    const glm::vec3 local = glm::inverse(parents[k].rotation) * (change * up) / parents[k].scale;
    clip.local(k, hips).translation += local;
  }
}

} // namespace

glm::quat meanRotation(const std::vector<glm::quat>& rotations) {
  if (rotations.empty()) {
    return {1.0F, 0.0F, 0.0F, 0.0F};
  }
  glm::vec4 sum(0.0F);
  for (const glm::quat& q : rotations) {
    const glm::quat aligned = alignHemisphere(q, rotations.front());
    sum += glm::vec4(aligned.x, aligned.y, aligned.z, aligned.w);
  }
  const float length = glm::length(sum);
  if (length < 1e-12F) {
    return rotations.front();
  }
  sum /= length;
  return {sum.w, sum.x, sum.y, sum.z};
}

glm::quat scaleRotationAbout(const glm::quat& q, const glm::quat& pivot, double factor) {
  const glm::quat delta = alignHemisphere(glm::inverse(pivot) * q, glm::quat(1, 0, 0, 0));
  const glm::vec3 v(delta.x, delta.y, delta.z);
  const float sine = glm::length(v);
  if (sine < 1e-9F) {
    return alignHemisphere(pivot, q);
  }
  const double angle = 2.0 * std::atan2(static_cast<double>(sine), static_cast<double>(delta.w));
  const double half = 0.5 * angle * factor;
  const glm::vec3 axis = v / sine;
  const glm::quat scaled(static_cast<float>(std::cos(half)),
                         axis * static_cast<float>(std::sin(half)));
  return alignHemisphere(glm::normalize(pivot * scaled), q);
}

void applyRange(Clip& clip, const HumanoidMapping& mapping, const Segmentation& segmentation,
                const RangeSettings& settings) {
  if (clip.frameCount() == 0 || segmentation.periods.empty()) {
    return;
  }
  const std::vector<PivotBlend> blend =
      periodPivotBlend(segmentation.periods, clip.frameCount(), isLoop(clip));
  std::vector<int> scaled;
  for (const RoleInfo& info : roleTable()) {
    const int joint = mapping.joint(info.role);
    const double factor = settings.scaleFor(info.role);
    if (joint >= 0 && joint < clip.jointCount() && factor != 1.0) {
      scaleJoint(clip, joint, segmentation.periods, blend, factor);
      scaled.push_back(joint);
    }
  }
  const int hips = mapping.joint(Role::hips);
  if (hips >= 0 && hips < clip.jointCount() && settings.bounce_scale != 1.0) {
    // Height is along the clip's +Y (the Clip convention), not the character's up, which leans
    // with the body and would mix forward travel into the bounce.
    scaleBounce(clip, hips, glm::vec3(0.0F, 1.0F, 0.0F), segmentation.periods, blend,
                settings.bounce_scale);
  }
  // Only the scaled joints' rotations changed; the others' tracks are continuous already.
  clip.makeHemisphereContinuous(scaled);
}

} // namespace emotionize
