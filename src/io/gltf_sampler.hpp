#pragma once
// Decoding and evaluating glTF animation samplers.
//
// Time: seconds of the document's timeline (keys need not start at 0). Evaluation clamps to the
// first and last key. Interpolation follows the glTF 2.0 spec:
// - LINEAR: lerp for vectors, shortest-arc slerp for rotations;
// - STEP: the value of the last key at or before t;
// - CUBICSPLINE: each key stores (in-tangent, value, out-tangent); between keys k and k+1 with
//   interval d and s in [0, 1]:
//     p(s) = (2s^3 - 3s^2 + 1) v_k + (s^3 - 2s^2 + s) d b_k + (-2s^3 + 3s^2) v_k+1
//            + (s^3 - s^2) d a_k+1
//   (b = out-tangent, a = in-tangent); rotations are normalized afterwards.
// Rotations are glTF [x, y, z, w] in the output and glm quaternions out of the evaluators.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/result.hpp"
#include "core/transform.hpp"
#include "io/gltf_accessor.hpp"

namespace emotionize {

enum class Interpolation { linear, step, cubicSpline };

// One sampler, decoded. times are strictly increasing and finite; output holds one element per
// key (three per key for CUBICSPLINE), every value finite.
struct SamplerTrack {
  Interpolation interpolation = Interpolation::linear;
  std::vector<float> times;
  AccessorFloats output;
};

// Decodes animations[animation].samplers[sampler] of a model that passed validateGltf(); key
// times that do not increase and non-finite values are Errors at the sampler's JSON path in
// `file`.
[[nodiscard]] Result<SamplerTrack> loadSamplerTrack(const tinygltf::Model& model, int animation,
                                                    int sampler, const std::string& file);

// The value of a VEC3 track (translation, scale) at time t.
[[nodiscard]] glm::vec3 sampleVec3(const SamplerTrack& track, double t);
// The unit rotation of a VEC4 track at time t.
[[nodiscard]] glm::quat sampleRotation(const SamplerTrack& track, double t);

} // namespace emotionize
