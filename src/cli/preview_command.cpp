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

#include <emotionize/preview.hpp>
#include <emotionize/write.hpp>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

struct PreviewCommandOptions {
  fs::path report;
  api::PreviewOptions source;
};

int runPreview(const PreviewCommandOptions& options) {
  Result<api::PreviewSource> preview = api::readPreviewSource(options.report, options.source);
  if (!preview) {
    spdlog::error("{}", preview.error().message());
    return kExitInputFailed;
  }
  Result<api::PreviewFiles> files = api::encodePreview(*preview, options.report);
  if (!files) {
    spdlog::error("{}", files.error().message());
    return kExitOutputFailed;
  }
  for (const api::PreviewFile& file : files->files) {
    if (Status written = api::writeFileAtomically(file.path, file.bytes); !written) {
      spdlog::error("{}", written.error().message());
      return kExitOutputFailed;
    }
    spdlog::info("wrote {}", file.path.string());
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
  sub->add_option("--bvh-scale", options->source.bvh_scale,
                  "BVH units to metres, as given to the conversion (default: detected)");
  return {sub, [options]() {
            setupLogging(LogFormat::text, Verbosity::normal);
            return runPreview(*options);
          }};
}

} // namespace emotionize
