#include "pipeline/preview_output.hpp"

#include "modify/speed.hpp"
#include "preview/filmstrip.hpp"
#include "preview/player_page.hpp"

namespace emotionize {

PreviewPaths previewPathsFor(const std::filesystem::path& report) {
  std::string stem = report.filename().string();
  const std::string suffix = ".report.json";
  if (stem.size() > suffix.size() && stem.ends_with(suffix)) {
    stem.erase(stem.size() - suffix.size());
  }
  return {report.parent_path() / (stem + ".preview.png"),
          report.parent_path() / (stem + ".preview.html")};
}

Result<std::size_t> choosePreviewAnimation(const std::filesystem::path& input,
                                           const std::vector<Clip>& clips,
                                           const std::string& name) {
  if (clips.empty()) {
    return Error{input.string(), "no animation to preview"};
  }
  if (name.empty()) {
    return std::size_t{0};
  }
  std::string names;
  for (std::size_t i = 0; i < clips.size(); ++i) {
    if (clips[i].name == name) {
      return i;
    }
    names += (i == 0 ? "'" : ", '") + clips[i].name + "'";
  }
  return Error{input.string(), "--preview-clip '" + name +
                                   "': no animation of that name (the file has " + names + ")"};
}

PreviewInput previewFromPipeline(const std::filesystem::path& input, const PreviewSource& source,
                                 std::vector<unsigned char> sourceGltf,
                                 std::vector<PreviewVariant> variants) {
  PreviewInput preview;
  preview.input_name = input.filename().string();
  preview.rows.push_back({kSourceRowName, source.clip, source.mapping, identityWarp(source.clip),
                          source.segmentation, std::nullopt, std::move(sourceGltf)});
  for (PreviewVariant& variant : variants) {
    Segmentation warped = warpSegmentation(source.segmentation, variant.warp);
    preview.rows.push_back({std::move(variant.name), std::move(variant.clip), source.mapping,
                            std::move(variant.warp), std::move(warped), variant.change,
                            std::move(variant.gltf)});
  }
  return preview;
}

Result<EncodedPreview> encodePreviewFiles(const PreviewInput& preview, const PreviewPaths& paths) {
  Result<std::vector<unsigned char>> png = drawFilmstrip(preview);
  if (!png) {
    return png.error();
  }
  EncodedPreview out;
  out.paths.push_back(paths.png);
  out.files.push_back(std::move(png.value()));
  Result<std::string> page = buildPlayerPage(preview);
  if (page) {
    out.paths.push_back(paths.html);
    out.files.emplace_back(page->begin(), page->end());
  } else {
    out.refused = page.error();
  }
  return out;
}

Result<EncodedPreview> encodePreview(const std::filesystem::path& input,
                                     const std::filesystem::path& report,
                                     const PreviewSource& source, const GltfSource* gltf,
                                     const GltfWriteOptions& options,
                                     std::vector<PreviewVariant> variants) {
  Result<std::vector<unsigned char>> sourceGltf = encodeGltf({source.clip}, gltf, options);
  if (!sourceGltf) {
    return sourceGltf.error();
  }
  const PreviewInput preview =
      previewFromPipeline(input, source, std::move(sourceGltf.value()), std::move(variants));
  return encodePreviewFiles(preview, previewPathsFor(report));
}

} // namespace emotionize
