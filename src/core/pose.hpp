#pragma once
// Forward kinematics and sampling over a Clip.
//
// Space: "local" transforms are relative to the parent joint (as stored in a Clip); "model"
// transforms are relative to the clip's origin (the world of the file, metres, +Y up).

#include <span>
#include <vector>

#include "core/clip.hpp"
#include "core/joint_subset.hpp"

namespace emotionize {

// model[i] = model[parent[i]] * local[i], in one forward pass (parents precede children).
void localToModel(const Skeleton& skeleton, std::span<const Transform> local,
                  std::vector<Transform>& model);

// The same for the joints of `subset` only: model[j] for j in subset.joints() is exactly what
// the whole-skeleton pass gives; the other entries are left as they were. `model` is resized to
// local.size().
void localToModel(const Skeleton& skeleton, std::span<const Transform> local,
                  const JointSubset& subset, std::vector<Transform>& model);

// Model-space transform of one joint: composes only its ancestors, with the same products in
// the same order as localToModel, so it equals localToModel(...)[joint] exactly at the cost of
// the joint's depth instead of the whole skeleton.
[[nodiscard]] Transform jointModel(const Skeleton& skeleton, std::span<const Transform> local,
                                   int joint);

// Model-space transforms of `joint` and its ancestors only: model[j] for those j is exactly what
// localToModel gives; the other entries are left as they were. `model` is resized to
// local.size(). For an IK chain, which reads a few joints along one path from the root.
void ancestorsToModel(const Skeleton& skeleton, std::span<const Transform> local, int joint,
                      std::vector<Transform>& model);

// The local pose of one frame, as a view into the clip.
[[nodiscard]] std::span<const Transform> framePose(const Clip& clip, int frame);

// Model-space transforms of every joint at one frame.
[[nodiscard]] std::vector<Transform> modelPose(const Clip& clip, int frame);

// Model-space positions of every joint at every frame: positions[k * jointCount + j].
[[nodiscard]] std::vector<glm::vec3> modelPositions(const Clip& clip);

// Model-space positions of the subset's joints at every frame:
// positions[k * subset.size() + subset.column(j)].
[[nodiscard]] std::vector<glm::vec3> modelPositions(const Clip& clip, const JointSubset& subset);

// Largest extent of the bounding box of the rest pose's joint positions, in the skeleton's
// units: a size measure that does not assume which way the rest pose stands.
[[nodiscard]] float restPoseExtent(const Skeleton& skeleton);

// The clip restricted to the subset's joints: joint subset.column(j) of the result is joint j
// of `clip`, with the same name, rest and local transforms, and parents renumbered. The subset
// holds every ancestor, so model transforms of the result are bit-identical to the clip's.
[[nodiscard]] Clip extractJoints(const Clip& clip, const JointSubset& subset);

// The local pose at `frame` (fractional, in frames since the clip's start), interpolating
// between the neighbouring samples; clamped to the clip's range.
void sampleLocalPose(const Clip& clip, double frame, std::vector<Transform>& out);
// The same written into `out`, which holds jointCount() transforms (e.g. a frame of a clip).
void sampleLocalPose(const Clip& clip, double frame, std::span<Transform> out);

// The same for the joints of `subset` only: out[j] for j in subset.joints(); the other entries
// are left as they were. `out` is resized to the clip's joint count.
void sampleLocalPose(const Clip& clip, double frame, const JointSubset& subset,
                     std::vector<Transform>& out);

} // namespace emotionize
