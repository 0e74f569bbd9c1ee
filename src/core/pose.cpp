#include "core/pose.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace emotionize {

void localToModel(const Skeleton& skeleton, std::span<const Transform> local,
                  std::vector<Transform>& model) {
  model.resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    const int parent = skeleton.parents[i];
    model[i] = parent < 0 ? local[i] : model[parent] * local[i];
  }
}

void localToModel(const Skeleton& skeleton, std::span<const Transform> local,
                  const JointSubset& subset, std::vector<Transform>& model) {
  model.resize(local.size());
  for (const int i : subset.joints()) {
    const int parent = skeleton.parents[i];
    model[i] = parent < 0 ? local[i] : model[parent] * local[i];
  }
}

namespace {

// Calls visit(j) for `joint` and each of its ancestors, root first. The path is kept on the
// stack: this runs per joint and frame in hot loops.
template <class Visit> void visitAncestry(const Skeleton& skeleton, int joint, Visit visit) {
  constexpr size_t kInline = 64;
  std::array<int, kInline> inlinePath{};
  std::vector<int> deepPath;
  size_t depth = 0;
  for (int j = joint; j >= 0; j = skeleton.parents[j]) {
    ++depth;
  }
  std::span<int> path(inlinePath.data(), std::min(depth, kInline));
  if (depth > kInline) {
    deepPath.resize(depth);
    path = deepPath;
  }
  size_t i = depth;
  for (int j = joint; j >= 0; j = skeleton.parents[j]) {
    path[--i] = j;
  }
  for (const int j : path) {
    visit(j);
  }
}

} // namespace

Transform jointModel(const Skeleton& skeleton, std::span<const Transform> local, int joint) {
  Transform model;
  visitAncestry(skeleton, joint,
                [&](int j) { model = skeleton.parents[j] < 0 ? local[j] : model * local[j]; });
  return model;
}

void ancestorsToModel(const Skeleton& skeleton, std::span<const Transform> local, int joint,
                      std::vector<Transform>& model) {
  model.resize(local.size());
  visitAncestry(skeleton, joint, [&](int j) {
    const int parent = skeleton.parents[j];
    model[j] = parent < 0 ? local[j] : model[parent] * local[j];
  });
}

std::span<const Transform> framePose(const Clip& clip, int frame) {
  return {clip.frames.data() + static_cast<size_t>(frame) * clip.jointCount(),
          static_cast<size_t>(clip.jointCount())};
}

std::vector<Transform> modelPose(const Clip& clip, int frame) {
  std::vector<Transform> model;
  localToModel(clip.skeleton, framePose(clip, frame), model);
  return model;
}

std::vector<glm::vec3> modelPositions(const Clip& clip) {
  std::vector<int> all(static_cast<size_t>(clip.jointCount()));
  std::iota(all.begin(), all.end(), 0);
  return modelPositions(clip, JointSubset(clip.skeleton, all));
}

std::vector<glm::vec3> modelPositions(const Clip& clip, const JointSubset& subset) {
  std::vector<glm::vec3> positions;
  positions.reserve(static_cast<size_t>(clip.frameCount()) * subset.joints().size());
  std::vector<Transform> model;
  for (int k = 0; k < clip.frameCount(); ++k) {
    localToModel(clip.skeleton, framePose(clip, k), subset, model);
    for (const int j : subset.joints()) {
      positions.push_back(model[j].translation);
    }
  }
  return positions;
}

float restPoseExtent(const Skeleton& skeleton) {
  std::vector<Transform> model;
  localToModel(skeleton, skeleton.rest, model);
  glm::vec3 low(std::numeric_limits<float>::max());
  glm::vec3 high(std::numeric_limits<float>::lowest());
  for (const Transform& t : model) {
    low = glm::min(low, t.translation);
    high = glm::max(high, t.translation);
  }
  const glm::vec3 extent = high - low;
  return std::max({extent.x, extent.y, extent.z});
}

Clip extractJoints(const Clip& clip, const JointSubset& subset) {
  Clip part;
  part.name = clip.name;
  part.fps = clip.fps;
  part.start_time_s = clip.start_time_s;
  for (const int j : subset.joints()) {
    const int parent = clip.skeleton.parents[j];
    part.skeleton.add(clip.skeleton.names[j], parent < 0 ? -1 : subset.column(parent),
                      clip.skeleton.rest[j]);
  }
  part.frames.reserve(static_cast<size_t>(clip.frameCount()) * subset.joints().size());
  for (int k = 0; k < clip.frameCount(); ++k) {
    for (const int j : subset.joints()) {
      part.frames.push_back(clip.local(k, j));
    }
  }
  return part;
}

namespace {

// The two samples around a fractional frame (clamped to the clip) and the weight of the second.
struct SamplePair {
  int k0 = 0;
  int k1 = 0;
  float t = 0.0F;
};

SamplePair samplePair(const Clip& clip, double frame) {
  const int last = clip.frameCount() - 1;
  const double clamped = std::clamp(frame, 0.0, static_cast<double>(last));
  const int k0 = std::min(static_cast<int>(std::floor(clamped)), last);
  return {k0, std::min(k0 + 1, last), static_cast<float>(clamped - k0)};
}

Transform sampleJoint(const Clip& clip, const SamplePair& at, int joint) {
  return at.t == 0.0F ? clip.local(at.k0, joint)
                      : interpolate(clip.local(at.k0, joint), clip.local(at.k1, joint), at.t);
}

} // namespace

void sampleLocalPose(const Clip& clip, double frame, std::vector<Transform>& out) {
  out.resize(clip.jointCount());
  sampleLocalPose(clip, frame, std::span<Transform>(out));
}

void sampleLocalPose(const Clip& clip, double frame, std::span<Transform> out) {
  const SamplePair at = samplePair(clip, frame);
  const std::span<const Transform> a = framePose(clip, at.k0);
  if (at.t == 0.0F) {
    std::copy(a.begin(), a.end(), out.begin());
    return;
  }
  const std::span<const Transform> b = framePose(clip, at.k1);
  for (size_t j = 0; j < a.size(); ++j) {
    out[j] = interpolate(a[j], b[j], at.t);
  }
}

void sampleLocalPose(const Clip& clip, double frame, const JointSubset& subset,
                     std::vector<Transform>& out) {
  const SamplePair at = samplePair(clip, frame);
  out.resize(clip.jointCount());
  for (const int j : subset.joints()) {
    out[j] = sampleJoint(clip, at, j);
  }
}

} // namespace emotionize
