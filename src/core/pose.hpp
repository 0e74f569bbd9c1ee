#pragma once
// Forward kinematics and sampling over a Clip.
//
// Space: "local" transforms are relative to the parent joint (as stored in a Clip); "model"
// transforms are relative to the clip's origin (the world of the file, metres, +Y up).

#include <span>
#include <vector>

#include "core/clip.hpp"

namespace emotionize {

// model[i] = model[parent[i]] * local[i], in one forward pass (parents precede children).
void localToModel(const Skeleton& skeleton, std::span<const Transform> local,
                  std::vector<Transform>& model);

// Model-space transform of one joint: composes only its ancestors, with the same products in
// the same order as localToModel, so it equals localToModel(...)[joint] exactly at the cost of
// the joint's depth instead of the whole skeleton.
[[nodiscard]] Transform jointModel(const Skeleton& skeleton, std::span<const Transform> local,
                                   int joint);

// The local pose of one frame, as a view into the clip.
[[nodiscard]] std::span<const Transform> framePose(const Clip& clip, int frame);

// Model-space transforms of every joint at one frame.
[[nodiscard]] std::vector<Transform> modelPose(const Clip& clip, int frame);

// Model-space positions of every joint at every frame: positions[k * jointCount + j].
[[nodiscard]] std::vector<glm::vec3> modelPositions(const Clip& clip);

// Largest extent of the bounding box of the rest pose's joint positions, in the skeleton's
// units: a size measure that does not assume which way the rest pose stands.
[[nodiscard]] float restPoseExtent(const Skeleton& skeleton);

// The local pose at `frame` (fractional, in frames since the clip's start), interpolating
// between the neighbouring samples; clamped to the clip's range.
void sampleLocalPose(const Clip& clip, double frame, std::vector<Transform>& out);
// The same written into `out`, which holds jointCount() transforms (e.g. a frame of a clip).
void sampleLocalPose(const Clip& clip, double frame, std::span<Transform> out);

} // namespace emotionize
