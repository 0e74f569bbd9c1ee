// include/emotionize/preview.hpp over preview/report_source.hpp and pipeline/preview_output.hpp.

#include <emotionize/preview.hpp>

#include "api/handles.hpp"
#include "pipeline/preview_output.hpp"
#include "preview/report_source.hpp"

namespace emotionize::api {

struct PreviewSource::Impl {
  PreviewInput input;
};

Result<PreviewSource> readPreviewSource(const std::filesystem::path& report,
                                        const PreviewOptions& options) {
  ReportPreviewOptions source;
  source.input = options.input;
  source.clip = options.clip;
  source.read.bvh.scale_to_metres = options.bvh_scale;
  Result<PreviewInput> preview = previewFromReport(report, source);
  if (!preview) {
    return preview.error();
  }
  return detail::Access::make<PreviewSource>({std::move(preview.value())});
}

Result<PreviewFiles> encodePreview(const PreviewSource& source,
                                   const std::filesystem::path& report) {
  Result<EncodedPreview> encoded =
      encodePreviewFiles(detail::Access::impl(source).input, previewPathsFor(report));
  if (!encoded) {
    return encoded.error();
  }
  PreviewFiles out;
  for (std::size_t i = 0; i < encoded->paths.size(); ++i) {
    out.files.push_back({encoded->paths[i], std::move(encoded->files[i])});
  }
  out.refused = encoded->refused;
  return out;
}

} // namespace emotionize::api
