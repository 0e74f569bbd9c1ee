#pragma once
// The main command as a function: validates the options, plans every output, runs the batch
// and logs the summary. cli/convert_command.cpp fills ConvertOptions and turns the outcome
// into the exit code; tests call runConvert directly.

#include <istream>
#include <optional>

#include "core/result.hpp"
#include "pipeline/convert_options.hpp"
#include "pipeline/progress.hpp"
#include "pipeline/summary.hpp"

namespace emotionize {

struct ConvertOutcome {
  std::optional<Error> usage_error; // set when nothing was started (exit 1)
  BatchSummary summary;
};

// standardInput is read only when an input argument is "-".
[[nodiscard]] ConvertOutcome runConvert(const ConvertOptions& options, std::istream& standardInput,
                                        ProgressStyle progress);

} // namespace emotionize
