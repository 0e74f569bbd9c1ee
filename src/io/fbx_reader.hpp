#pragma once
// Reads FBX (binary and ASCII FBX 7.x, .fbx) and Collada (.dae) files through Assimp into clips,
// plus, when the file has a skinned mesh, a glTF document (io/gltf_source.hpp) holding the
// skeleton's nodes, the meshes (positions, normals, UVs, joints/weights), skins and materials,
// so the writer keeps them as it keeps a glTF input's. Nothing past this reader knows the input
// was FBX.
//
// Before Assimp runs, an .fbx passes checkFbxContainer() (io/fbx_container.hpp): damaged binary
// files and FBX 6 or older are refused with the byte offset and what was wrong.
//
// Skeleton: the scene's nodes with Assimp's $AssimpFbx$ helper nodes folded into their joints,
// under the rig's own names (io/assimp_scene.hpp). Units and axes: FBX GlobalSettings
// (UnitScaleFactor, up/front/coord axes) or, for Collada, the <unit> and <up_axis> Assimp puts
// on the scene's root: metres, +Y up. Rest: the bind pose where a skin gives one.
//
// Clips: one per animation stack (Collada: per Assimp animation), named after it ("AnimStack::"
// stripped), "animation<index>" when unnamed. FBX: sampled at the file's time mode (Assimp's
// ticks per second) when it lies in 1..120 fps; otherwise, and for Collada, the rate comes from
// the key spacing as for glTF (io/key_rate.hpp). Keys are interpolated linearly (slerp for
// rotations) with the glTF sampler's code. Nodes without keys hold their own transform.
// A stack that animates no joint is skipped (noted); none left is an error.
//
// Mesh: see io/fbx_document.hpp; when no skinned mesh can be carried, MotionFile::gltf stays null
// (the writer then draws the procedural body) and a note says why.
//
// Errors name the file: no skeleton, no animation, more than kMaxFbxTransforms joint-frames,
// files Assimp rejects (with its message).

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "core/result.hpp"
#include "io/motion_file.hpp"

namespace emotionize {

inline constexpr std::size_t kMaxFbxTransforms = std::size_t{1} << 24;
inline constexpr std::uintmax_t kMaxFbxFileBytes = std::uintmax_t{1} << 31;

[[nodiscard]] Result<MotionFile> readFbx(const std::filesystem::path& path);

} // namespace emotionize
