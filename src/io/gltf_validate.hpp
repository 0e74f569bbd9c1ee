#pragma once
// The validation pass over a parsed glTF document, run before anything reads from it.
// tinygltf parses the JSON but does not range-check most of what it returns; this pass does,
// so that reading accessors, walking nodes and sampling animations can index without checks.
//
// Checked (the first defect found is returned, named by its JSON path):
// - every index: buffer views -> buffers, accessors -> buffer views (also sparse indices and
//   values), nodes -> children / mesh / skin / camera, skins -> joints / skeleton /
//   inverseBindMatrices, meshes -> accessors / materials, scenes -> nodes, animation channels ->
//   sampler / target node, samplers -> input / output accessors;
// - byte ranges: a view lies inside its buffer; an accessor's
//   byteOffset + stride * (count - 1) + element size fits in its view; sparse index and value
//   arrays fit in theirs; an accessor without a view claims no more bytes than all buffers hold
//   (so a forged count is an error, not an allocation);
// - types: component and element types glTF allows, and per animation path (input SCALAR FLOAT;
//   translation/scale VEC3 FLOAT; rotation VEC4 FLOAT or normalized (u)byte/(u)short; weights
//   SCALAR), byteStride a multiple of 4 in [4, 252] and at least the element size;
// - counts: sampler output count = input count (x3 for CUBICSPLINE, x the morph target count for
//   weights), at least one key, each (node, path) animated at most once per animation;
// - the node hierarchy: no node that is its own child, has two parents or lies on a cycle;
//   scenes list root nodes only;
// - node TRS / matrix: right lengths, finite values, a non-zero rotation quaternion.
// Not checked here (needs the data, see io/gltf_sampler.hpp): key times increasing and finite
// sampler values.

#include <string>

#include <tiny_gltf.h>

#include "core/result.hpp"

namespace emotionize {

// An error at a JSON path of `file`: where = "rig.gltf: animations[2].samplers[0].output".
[[nodiscard]] Error gltfError(const std::string& file, const std::string& jsonPath,
                              std::string what);

// `file` is the name used in error locations (usually the input's file name).
[[nodiscard]] Status validateGltf(const tinygltf::Model& model, const std::string& file);

} // namespace emotionize
