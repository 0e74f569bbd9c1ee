// emotionize INPUT... : the main command. This first version only registers the command so the
// executable links; the batch (pipeline/convert.hpp) is wired in once the modifier chain lands.

#include <spdlog/spdlog.h>

#include "cli/commands.hpp"
#include "cli/exit_code.hpp"

namespace emotionize {

CommandAction addConvertCommand(CLI::App& app) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  app.add_option("inputs", *inputs, "BVH/glTF/GLB files, directories, @list.txt or -");
  return [inputs]() {
    if (inputs->empty()) {
      spdlog::error("no input files");
      return static_cast<int>(kExitUsage);
    }
    spdlog::error("conversion is not available in this build yet");
    return static_cast<int>(kExitInputFailed);
  };
}

} // namespace emotionize
