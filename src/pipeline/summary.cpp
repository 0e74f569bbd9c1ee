#include "pipeline/summary.hpp"

#include <spdlog/spdlog.h>

namespace emotionize {

BatchSummary summarize(const BatchResult& result, const std::vector<SkippedInput>& skipped) {
  BatchSummary summary;
  summary.skipped = skipped.size();
  for (std::size_t i = 0; i < result.outcomes.size(); ++i) {
    if (!result.finished[i]) {
      ++summary.not_started;
      continue;
    }
    switch (result.outcomes[i].kind) {
    case FileOutcome::Kind::converted: ++summary.converted; break;
    case FileOutcome::Kind::input_failed: ++summary.input_failed; break;
    case FileOutcome::Kind::output_failed: ++summary.output_failed; break;
    }
  }
  return summary;
}

void logSummary(const std::vector<std::filesystem::path>& inputs, const BatchResult& result,
                const std::vector<SkippedInput>& skipped, bool dryRun) {
  const BatchSummary summary = summarize(result, skipped);
  const std::size_t failed = summary.input_failed + summary.output_failed;
  const auto level = failed > 0 ? spdlog::level::err : spdlog::level::info;
  spdlog::log(level, "summary{}: {} converted, {} failed, {} skipped{}", dryRun ? " (dry run)" : "",
              summary.converted, failed, summary.skipped,
              summary.not_started > 0
                  ? ", " + std::to_string(summary.not_started) + " not started (interrupted)"
                  : std::string());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!result.finished[i] || result.outcomes[i].kind == FileOutcome::Kind::converted) {
      continue;
    }
    const char* what =
        result.outcomes[i].kind == FileOutcome::Kind::output_failed ? "not written" : "failed";
    spdlog::error("  {}: {}: {}", what, inputs[i].string(), result.outcomes[i].reason);
  }
  for (const SkippedInput& skip : skipped) {
    spdlog::warn("  skipped: {}: {}", skip.path.string(), skip.reason);
  }
}

} // namespace emotionize
