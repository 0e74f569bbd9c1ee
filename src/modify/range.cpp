#include "modify/range.hpp"

#include <cassert>
#include <cmath>
#include <span>
#include <vector>

#include "emotion/amplitude.hpp"
#include "modify/bounce.hpp"
#include "modify/period_factor.hpp"
#include "modify/period_pivot.hpp"

namespace emotionize {
namespace {

// The rotation from `pivot` to `q`, shortest arc, as axis and angle (0: q is the pivot).
struct Deviation {
  glm::vec3 axis{0.0F};
  double angle = 0.0;
};

Deviation deviationFrom(const glm::quat& q, const glm::quat& pivot) {
  const glm::quat delta = alignHemisphere(glm::inverse(pivot) * q, glm::quat(1, 0, 0, 0));
  const glm::vec3 v(delta.x, delta.y, delta.z);
  const float sine = glm::length(v);
  if (sine < 1e-9F) {
    return {};
  }
  return {v / sine, 2.0 * std::atan2(static_cast<double>(sine), static_cast<double>(delta.w))};
}

// The deviation as a rotation vector (axis times angle, radians).
glm::dvec3 rotationVector(const Deviation& deviation) {
  return glm::dvec3(deviation.axis) * deviation.angle;
}

// pivot · (the deviation with its angle times factor), in q's hemisphere.
glm::quat scaleDeviation(const glm::quat& q, const glm::quat& pivot, const Deviation& deviation,
                         double factor) {
  if (deviation.angle == 0.0) {
    return alignHemisphere(pivot, q);
  }
  const double half = 0.5 * deviation.angle * factor;
  const glm::quat scaled(static_cast<float>(std::cos(half)),
                         deviation.axis * static_cast<float>(std::sin(half)));
  return alignHemisphere(glm::normalize(pivot * scaled), q);
}

glm::quat pivotAt(const std::vector<glm::quat>& means, const PivotBlend& blend) {
  if (blend.period_a == blend.period_b || blend.weight == 0.0F) {
    return means[blend.period_a];
  }
  return glm::normalize(glm::slerp(means[blend.period_a],
                                   alignHemisphere(means[blend.period_b], means[blend.period_a]),
                                   blend.weight));
}

// Scales `joint` by `factor`, each period's factor solved so that its measured amplitude is the
// one scaling it about its own mean throughout would give.
void scaleJoint(Clip& clip, int joint, const std::vector<Period>& periods, bool loop,
                double factor) {
  const int frameCount = clip.frameCount();
  std::vector<glm::quat> input(static_cast<size_t>(frameCount));
  for (int k = 0; k < frameCount; ++k) {
    input[k] = clip.local(k, joint).rotation;
  }
  // A loop (Segmentation::loops) is scaled closed: its seam (the small turn from the last rotation
  // back to the first) is spread over the clip before and taken out after, so the scaled ends match
  // as well as the source's and a swing factor above 1 does not widen the seam.
  std::vector<glm::quat> closing(static_cast<size_t>(frameCount), glm::quat(1, 0, 0, 0));
  if (loop && frameCount > 1) {
    const glm::quat seam =
        alignHemisphere(glm::inverse(input.back()) * input.front(), glm::quat(1, 0, 0, 0));
    for (int k = 0; k < frameCount; ++k) {
      closing[k] = glm::slerp(glm::quat(1, 0, 0, 0), seam,
                              static_cast<float>(k) / static_cast<float>(frameCount - 1));
      input[k] = glm::normalize(input[k] * closing[k]);
    }
  }
  // The solver measures in the tangent space at each period's mean, where frame k of the
  // output is the rotation vector offset(k) + g(k) · deviation(k): a first-order picture of
  // the exact measure at a tenth of its cost per trial. It serves for the target as well, so
  // what the factors match is the measure's ratio.
  std::vector<glm::quat> means;
  std::vector<std::vector<Deviation>> fromMean(periods.size());
  std::vector<double> swing;
  std::vector<glm::dvec3> points;
  for (size_t p = 0; p < periods.size(); ++p) {
    const Period& period = periods[p];
    const auto track = std::span<const glm::quat>(input).subspan(
        period.start_frame, period.end_frame - period.start_frame + 1);
    means.push_back(pathWeightedMean(track).mean);
    points.clear();
    for (const glm::quat& q : track) {
      fromMean[p].push_back(deviationFrom(q, means[p]));
      points.push_back(rotationVector(fromMean[p].back()));
    }
    swing.push_back(pointAmplitude(points));
  }
  std::vector<double> target; // each period scaled about its own mean
  for (const double s : swing) {
    target.push_back(factor * s);
  }
  std::vector<double> steps;
  for (int k = 0; k + 1 < frameCount; ++k) {
    steps.push_back(angleBetween(input[k], input[k + 1]));
  }
  const std::vector<PivotBlend> blend = pathPivotBlend(periods, steps, loop);
  // The pivot does not depend on the factors the solver tries: each frame's deviation from it
  // is taken once (where it is a period's mean, the deviation is known already).
  const auto onMean = [&](int k) {
    return blend[k].period_a == blend[k].period_b || blend[k].weight == 0.0F;
  };
  std::vector<glm::quat> pivot(static_cast<size_t>(frameCount));
  std::vector<Deviation> deviation(static_cast<size_t>(frameCount));
  for (int k = 0; k < frameCount; ++k) {
    pivot[k] = pivotAt(means, blend[k]);
    const int a = blend[k].period_a;
    deviation[k] = onMean(k) ? fromMean[a][static_cast<size_t>(k - periods[a].start_frame)]
                             : deviationFrom(input[k], pivot[k]);
  }
  std::vector<std::vector<glm::dvec3>> offset(periods.size());
  std::vector<std::vector<glm::dvec3>> along(periods.size());
  for (size_t p = 0; p < periods.size(); ++p) {
    for (int k = periods[p].start_frame; k <= periods[p].end_frame; ++k) {
      const bool own = onMean(k) && blend[k].period_a == static_cast<int>(p);
      offset[p].push_back(own ? glm::dvec3(0.0)
                              : rotationVector(deviationFrom(pivot[k], means[p])));
      along[p].push_back(rotationVector(deviation[k]));
    }
  }
  const std::vector<double> g =
      solvePeriodFactors(blend, static_cast<int>(periods.size()), factor, target,
                         [&](int p, const std::vector<double>& perFrame) {
                           points.clear();
                           const int first = periods[p].start_frame;
                           for (int k = first; k <= periods[p].end_frame; ++k) {
                             const size_t i = static_cast<size_t>(k - first);
                             points.push_back(offset[p][i] + perFrame[k] * along[p][i]);
                           }
                           return pointAmplitude(points);
                         });
  const std::vector<double> perFrame = frameFactors(blend, g);
  for (int k = 0; k < frameCount; ++k) {
    clip.local(k, joint).rotation = glm::normalize(
        scaleDeviation(input[k], pivot[k], deviation[k], perFrame[k]) * glm::inverse(closing[k]));
  }
}

} // namespace

glm::quat scaleRotationAbout(const glm::quat& q, const glm::quat& pivot, double factor) {
  return scaleDeviation(q, pivot, deviationFrom(q, pivot), factor);
}

void applyRange(Clip& clip, const HumanoidMapping& mapping, const Segmentation& segmentation,
                const RangeSettings& settings) {
  assert(segmentation.periods.empty() || checkTiling(segmentation, clip.frameCount()).ok());
  if (clip.frameCount() == 0 || segmentation.periods.empty()) {
    return;
  }
  const bool loop = segmentation.loops;
  std::vector<int> scaled;
  for (const RoleInfo& info : roleTable()) {
    const int joint = mapping.joint(info.role);
    const double factor = settings.scaleFor(info.role);
    if (joint >= 0 && joint < clip.jointCount() && factor != 1.0) {
      scaleJoint(clip, joint, segmentation.periods, loop, factor);
      scaled.push_back(joint);
    }
  }
  scaleBounce(clip, mapping, segmentation, settings.bounce_scale);
  // Only the scaled joints' rotations changed; the others' tracks are continuous already.
  clip.makeHemisphereContinuous(scaled);
}

} // namespace emotionize
