// emotionize: turns neutral character animation into emotional variants.
// main() owns parsing and the exit code; the work lives in the libraries.

#include <exception>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <emotionize/version.hpp>

#include "cli/allocator_tuning.hpp"
#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/standard_descriptors.hpp"

namespace {

// Nothing escapes main: what no module turned into an Error (an allocation failure) is
// reported, and the run ends with the code of a failed input.
int runReporting(const emotionize::CommandAction& action) {
  try {
    return action();
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
  } catch (...) {
    spdlog::error("internal error");
  }
  return emotionize::kExitInputFailed;
}

} // namespace

int main(int argc, char** argv) {
  using namespace emotionize;
  openClosedStandardDescriptors();
  tuneAllocatorForClips();
  CLI::App app{"emotionize: turns neutral character animation (BVH, glTF) into emotional "
               "variants (glTF) with a period/segmentation report.",
               "emotionize"};
  app.set_version_flag("--version", std::string("emotionize ") + api::kVersion);
  app.require_subcommand(0, 1);

  const CommandAction convert = addConvertCommand(app);
  const std::vector<Subcommand> subcommands = {addMapCommand(app), addSegmentCommand(app),
                                               addAnalyzeCommand(app), addTracksCommand(app),
                                               addPreviewCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitUsage;
  }
  for (const Subcommand& subcommand : subcommands) {
    if (subcommand.app->parsed()) {
      return runReporting(subcommand.run);
    }
  }
  return runReporting(convert);
}
