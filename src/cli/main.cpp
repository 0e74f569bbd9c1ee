// emotionize: turns neutral character animation into emotional variants.
// main() owns parsing and the exit code; the work lives in the libraries.

#include <vector>

#include <CLI/CLI.hpp>

#include "build_config.hpp"

#include "cli/allocator_tuning.hpp"
#include "cli/commands.hpp"
#include "cli/exit_code.hpp"

int main(int argc, char** argv) {
  using namespace emotionize;
  tuneAllocatorForClips();
  CLI::App app{"emotionize: turns neutral character animation (BVH, glTF) into emotional "
               "variants (glTF) with a period/segmentation report.",
               "emotionize"};
  app.set_version_flag("--version", std::string("emotionize ") + build::kVersion);
  app.require_subcommand(0, 1);

  const CommandAction convert = addConvertCommand(app);
  const std::vector<Subcommand> subcommands = {addMapCommand(app), addSegmentCommand(app),
                                               addAnalyzeCommand(app), addPreviewCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitUsage;
  }
  for (const Subcommand& subcommand : subcommands) {
    if (subcommand.app->parsed()) {
      return subcommand.run();
    }
  }
  return convert();
}
