#pragma once
// Reads a .gltf (data URIs or files next to it) or .glb into clips plus the parsed document.
//
// Skeleton: one clip joint per node of the document, depth-first from the roots of the node
// forest (roots and children in document order), so parents precede children. Joint names are
// node names; an unnamed node is "node<index>"; a name already taken by a node with a lower
// index gets "#<index>" appended ("Bone", "Bone#7"). Rest = the node's TRS, or its decomposed
// `matrix`.
//
// Clips: one per animation, in document order, named after the animation or
// "animation<index>". Joints without a channel hold their rest transform; weights (morph)
// channels are left to the document (MotionFile::gltf), not the clip. start_time_s is the
// earliest key of the animation.
//
// Sampling rate (glTF has no fps), per animation: from the key spacing of all its samplers
// (io/key_rate.hpp); keys on the chosen grid are kept exactly; MotionFile::notes says what was
// chosen.
//
// Safety: the document passes validateGltf() (io/gltf_validate.hpp) before any use. A buffer or
// image URI that leaves the input's folder (`../x.bin`, `/abs/x.bin`, a symlink out) is refused;
// images are never decoded (their encoded bytes stay in Image::image with as_is = true). Errors
// name the file and the JSON path; a clip of more than kMaxGltfTransforms joint-frames is an
// error, not an allocation.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

#include "core/result.hpp"
#include "io/motion_file.hpp"

namespace emotionize {

inline constexpr std::size_t kMaxGltfTransforms = std::size_t{1} << 24;

[[nodiscard]] Result<MotionFile> readGltf(const std::filesystem::path& path);

// A .gltf or .glb held in memory, named `name` (io/gltf_load.hpp parseGltfDocument): its
// MotionFile::path is `name`.
[[nodiscard]] Result<MotionFile> parseGltf(std::span<const unsigned char> bytes,
                                           const std::string& name);

} // namespace emotionize
