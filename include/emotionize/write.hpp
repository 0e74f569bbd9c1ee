#pragma once
// emotionize public API: writing variants and the report.
//
// glTF output (.glb, or .gltf with embedded buffers): a glTF input keeps its whole document
// (meshes, skins, materials, extensions); only its animations are replaced, with the variant's
// names. A BVH input (or Motion::fromClips) gets a node per joint, a skin and, unless
// body_mesh is off, a procedural body mesh. Every output passes the Khronos glTF-Validator.
// BVH output: one animation per file; a BVH input's hierarchy, channels and units are kept.
//
// The bytes are the command line's for the same input and options: a program that loads
// walk.bvh, applies "sad" with ApplyOptions{} and encodes as glb gets the very bytes of
// `emotionize walk.bvh --emotion sad`'s walk.sad.glb.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <emotionize/apply.hpp>
#include <emotionize/prepare.hpp>
#include <emotionize/result.hpp>

namespace emotionize::api {

enum class OutputFormat { glb, gltf, bvh };

struct EncodeOptions {
  std::optional<OutputFormat> format; // unset = the input's (BVH, FBX, Collada, clips -> glb)
  bool body_mesh = true;              // the procedural body for inputs without a mesh
};

// The variant's file. Errors: BVH output of a variant with several animations.
[[nodiscard]] Result<std::vector<unsigned char>> encode(const Variant& variant,
                                                        const EncodeOptions& options = {});

// The format encode() picks when EncodeOptions::format is unset.
[[nodiscard]] OutputFormat defaultFormat(const Motion& motion);
[[nodiscard]] const char* extensionOf(OutputFormat format); // "glb", "gltf", "bvh"

// Writes `bytes` to a temporary file beside `path` and renames it over `path`, so `path` is
// never a partial file (the folder must exist). The first write into a folder removes the
// temporary files a killed run of emotionize on this host left there, and logs that through
// spdlog's default logger. Safe from several threads at once. Errors name the path.
[[nodiscard]] Status writeFileAtomically(const std::filesystem::path& path,
                                         std::span<const unsigned char> bytes);

// One variant as the report lists it: the file it was written to (its name goes into the
// report) and the variant.
struct ReportedVariant {
  const Variant* variant = nullptr;
  std::filesystem::path output;
};

// The report document (docs/report.md, schema docs/report.schema.json) as its JSON text: the
// input, the joint mapping and, per animation, the periods, foot contacts and what each
// variant did. With no variants: the segmentation report of `emotionize segment`.
[[nodiscard]] std::string reportJson(const PreparedMotion& prepared,
                                     std::span<const ReportedVariant> variants = {});

} // namespace emotionize::api
