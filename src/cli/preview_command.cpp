// emotionize preview REPORT.json: draws the filmstrip picture and builds the player page of a
// conversion again, from its report and the outputs it names (preview/report_source.hpp),
// without converting; both are written beside the report, atomically.
// Exit codes: 2 when the report, the input or an output cannot be read; 3 when a file cannot
// be written or the page is refused as too large (the picture is still written).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"
#include "io/atomic_file.hpp"
#include "pipeline/preview_output.hpp"
#include "preview/report_source.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

struct PreviewCommandOptions {
  fs::path report;
  ReportPreviewOptions source;
  std::optional<double> bvh_scale;
};

int runPreview(PreviewCommandOptions options) {
  options.source.read.bvh.scale_to_metres = options.bvh_scale;
  Result<PreviewInput> preview = previewFromReport(options.report, options.source);
  if (!preview) {
    spdlog::error("{}", preview.error().message());
    return kExitInputFailed;
  }
  Result<EncodedPreview> files = encodePreviewFiles(*preview, previewPathsFor(options.report));
  if (!files) {
    spdlog::error("{}", files.error().message());
    return kExitOutputFailed;
  }
  for (size_t i = 0; i < files->paths.size(); ++i) {
    if (Status written = writeFileAtomically(files->paths[i], files->files[i]); !written) {
      spdlog::error("{}", written.error().message());
      return kExitOutputFailed;
    }
    spdlog::info("wrote {}", files->paths[i].string());
  }
  if (files->refused) {
    spdlog::error("{}", files->refused->message());
    return kExitOutputFailed;
  }
  return kExitSuccess;
}

} // namespace

Subcommand addPreviewCommand(CLI::App& app) {
  auto options = std::make_shared<PreviewCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "preview", "Draw REPORT's {stem}.preview.png and .html again from the report and its "
                 "outputs, without converting");
  sub->add_option("report", options->report, "a report written by a conversion")->required();
  sub->add_option("--input", options->source.input,
                  "the input file (default: the report's input.path, from the current folder "
                  "or the report's)");
  sub->add_option("--preview-clip", options->source.clip,
                  "the animation to preview (default: the first)");
  sub->add_option("--bvh-scale", options->bvh_scale,
                  "BVH units to metres, as given to the conversion (default: detected)");
  return {sub, [options]() {
            setupLogging(LogFormat::text, Verbosity::normal);
            return runPreview(*options);
          }};
}

} // namespace emotionize
