#pragma once
// The commands of the emotionize executable. Each add*Command registers its options on `app`
// (the convert command on the top-level app, the others as subcommands) and returns the action
// that main() runs once parsing succeeded; the action returns the process exit code
// (cli/exit_code.hpp). Parsing itself never does work.

#include <functional>

#include <CLI/CLI.hpp>

namespace emotionize {

using CommandAction = std::function<int()>;

struct Subcommand {
  CLI::App* app = nullptr; // the subcommand, owned by the parent app
  CommandAction run;
};

// emotionize INPUT... [--emotion sad,...] : the main job, on the top-level app.
CommandAction addConvertCommand(CLI::App& app);
// emotionize map INPUT : prints (and can write) the joint mapping.
Subcommand addMapCommand(CLI::App& app);
// emotionize segment INPUT : prints the periods and writes the segmentation report.
Subcommand addSegmentCommand(CLI::App& app);
// emotionize analyze --neutral N --emotional E : measures paired takes, writes a profile.
Subcommand addAnalyzeCommand(CLI::App& app);
// emotionize tracks INPUT : the mapped joints' model-space positions per frame, as CSV.
Subcommand addTracksCommand(CLI::App& app);
// emotionize preview REPORT.json : draws a conversion's preview again from its report.
Subcommand addPreviewCommand(CLI::App& app);

} // namespace emotionize
