#pragma once
// --preview: the filmstrip picture and the player page of one converted input, built from the
// pipeline's own results (the source clip, its mapping and segmentation, each variant's clip,
// time warp and measured changes, and the encoded files) and written beside the report as
// {stem}.preview.png and {stem}.preview.html.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "io/gltf_writer.hpp"
#include "preview/preview_input.hpp"

namespace emotionize {

struct PreviewPaths {
  std::filesystem::path png;
  std::filesystem::path html;
};

// Beside the report: "walk.report.json" -> "walk.preview.png", "walk.preview.html".
[[nodiscard]] PreviewPaths previewPathsFor(const std::filesystem::path& report);

// The index of the animation to preview: the one called `name`, or the first when `name` is
// empty. Errors name the input, the asked name and the animations there are.
[[nodiscard]] Result<std::size_t> choosePreviewAnimation(const std::filesystem::path& input,
                                                         const std::vector<Clip>& clips,
                                                         const std::string& name);

// One variant as the pipeline produced it.
struct PreviewVariant {
  std::string name;
  Clip clip;
  TimeWarp warp;
  MeasuredChange change;
  std::vector<unsigned char> gltf;
};

// The previewed animation of the input, as the pipeline found it.
struct PreviewSource {
  const Clip& clip;
  const HumanoidMapping& mapping;
  const Segmentation& segmentation;
};

// Row 0 is the source (identity warp, its segmentation), then one row per variant with the
// source's segmentation moved through its warp; every row shares the source's mapping (outputs
// keep the source's skeleton).
[[nodiscard]] PreviewInput previewFromPipeline(const std::filesystem::path& input,
                                               const PreviewSource& source,
                                               std::vector<unsigned char> sourceGltf,
                                               std::vector<PreviewVariant> variants);

// The preview files to write: paths[i] gets files[i]. The picture is always there; the page is
// left out when buildPlayerPage refused it (too large), and `refused` says why.
struct EncodedPreview {
  std::vector<std::filesystem::path> paths;
  std::vector<std::vector<unsigned char>> files;
  std::optional<Error> refused;
};

// Draws the picture and builds the page of `preview` for `paths`.
[[nodiscard]] Result<EncodedPreview> encodePreviewFiles(const PreviewInput& preview,
                                                        const PreviewPaths& paths);

// Encodes the source clip alone as the player's first file (with the input's glTF document
// when there is one), then draws and builds both files beside `report`. Errors: encoding
// failed.
[[nodiscard]] Result<EncodedPreview>
encodePreview(const std::filesystem::path& input, const std::filesystem::path& report,
              const PreviewSource& source, const GltfSource* gltf, const GltfWriteOptions& options,
              std::vector<PreviewVariant> variants);

} // namespace emotionize
