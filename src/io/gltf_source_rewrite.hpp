#pragma once
// The part of the glTF writer that turns a source document (glTF input) into the document that
// receives the processed clips.
//
// rewriteSourceDocument copies source.model into buffer.model() and:
// - takes its animations out; for clip i it keeps the morph-target "weights" channels of the
//   source animation named clip.name (an unnamed source animation k is matched by the reader's
//   name "animation<k>"; several clips of one name share the animation, as the first not yet
//   taken and then the first), since a Clip carries no weights; when the clip no longer spans the
//   source animation's keys (a time warp), their key times are stretched linearly onto the
//   clip's span, so they start and end with it; the source animation's extras and extensions
//   are kept too;
// - drops the accessors that only the dropped channels used, and the buffer views that only
//   those accessors used, renumbering every reference (meshes, morph targets, skins, sparse
//   accessors, images, kept channels). Documents that use extensions holding accessor or buffer
//   view indices (Draco, GPU instancing) keep the old data instead, unused; meshopt-compressed
//   documents (data in buffers no view covers) are refused;
// - packs every remaining buffer view into `buffer` (each keeps its offset modulo 4, so the
//   accessors inside stay aligned), and moves each image's encoded bytes, when the reader kept
//   them (Image::image with as_is, as the reader's no-op image loader stores them), into a
//   buffer view of its own, so data: URI and external images survive byte for byte wherever the
//   output goes.
// Returns one animation per clip, holding only the kept weights channels and their samplers.

#include <vector>

#include <tiny_gltf.h>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "io/gltf_document.hpp"
#include "io/gltf_source.hpp"

namespace emotionize {

Result<std::vector<tinygltf::Animation>>
rewriteSourceDocument(const GltfSource& source, const std::vector<Clip>& clips, GltfBuffer& buffer);

} // namespace emotionize
