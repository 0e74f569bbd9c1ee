#pragma once
// emotionize public API: loading motion. A Motion is one input's animations in the library's
// canonical form (clip.hpp: metres, +Y up, uniformly sampled), plus what the writers keep of
// the input (a glTF input's whole document, a BVH input's channel layout), so a variant can be
// written back onto the original character.
//
// Loading does what the command line does before mapping: the file is parsed and validated
// (errors name the file, the line or JSON path and what was expected), a BVH input is turned
// +Y up and +Z facing (LoadOptions::up), and a clip keyed sparser than 30 fps is resampled at
// the first whole multiple of its rate at or above 30 fps. What the reader decided on the
// caller's behalf (units detected, rate chosen) is in notes().
//
// A Motion is immutable and cheap to copy (copies share the data); distinct Motions may be
// used from different threads at once, and so may one Motion, since nothing changes it.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <emotionize/character.hpp>
#include <emotionize/clip.hpp>
#include <emotionize/result.hpp>

namespace emotionize::api {

namespace detail {
struct Access; // the library's own access to the handles' contents
} // namespace detail

enum class UpAxis { detect, y, z };

struct LoadOptions {
  std::optional<double> bvh_scale; // BVH units to metres; unset = detected from the skeleton
  UpAxis up = UpAxis::detect;      // BVH input's up axis (detected from the character)
  // The mapping used to detect a BVH input's up axis (the same one prepare() should get).
  Character character;
};

class Motion {
public:
  // The input's name as given when loading ("walk.bvh"): errors, the report's input path and
  // output animation names ({stem}) come from it.
  [[nodiscard]] const std::string& name() const;
  // "bvh", "gltf", "glb", "fbx", "dae", or "clips" for Motion::fromClips.
  [[nodiscard]] std::string format() const;
  [[nodiscard]] std::size_t animationCount() const;
  // The animation's name for outputs: its own, else the input's stem ("walk"), or
  // "{stem}_{index}" when the input holds several unnamed ones. index < animationCount().
  [[nodiscard]] std::string animationName(std::size_t index) const;
  // A copy of animation `index` as plain data.
  [[nodiscard]] ClipData clip(std::size_t index) const;
  [[nodiscard]] const std::vector<std::string>& notes() const;

  // Clips built in memory (clip.hpp's rules; all must share the first one's joints). `name`
  // plays the part of a file name ("hero.glb": the stem names unnamed clips). Written as glTF,
  // they get a node per joint, a skin and a procedural body mesh, as a BVH input does.
  [[nodiscard]] static Result<Motion> fromClips(std::vector<ClipData> clips,
                                                const std::string& name);

  struct Impl; // opaque: defined inside the library

private:
  Motion() = default; // made by the library only
  std::shared_ptr<const Impl> impl_;
  friend struct detail::Access;
};

// By extension: .bvh, .gltf, .glb, .fbx, .dae (any letter case). A glTF's buffers and images
// must lie in its folder.
[[nodiscard]] Result<Motion> loadMotionFile(const std::filesystem::path& path,
                                            const LoadOptions& options = {});

// BVH text held in memory; `name` names it in errors ("walk.bvh").
[[nodiscard]] Result<Motion> loadBvhText(std::string_view text, const std::string& name,
                                         const LoadOptions& options = {});

// A .glb container or .gltf JSON held in memory (told by the first bytes); `name` names it in
// errors. Buffers and images must be inside (a GLB's binary chunk or data: URIs): a URI that
// names a file is an error, since there is no folder to read it from.
[[nodiscard]] Result<Motion> loadGltfBytes(std::span<const unsigned char> bytes,
                                           const std::string& name,
                                           const LoadOptions& options = {});

} // namespace emotionize::api
