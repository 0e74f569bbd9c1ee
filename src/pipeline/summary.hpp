#pragma once
// The end-of-batch summary: how many inputs were converted, failed (with the reason for each)
// and skipped, logged through spdlog. The counts also decide the exit code (cli/).

#include <cstddef>
#include <filesystem>
#include <vector>

#include "pipeline/batch.hpp"
#include "pipeline/input_list.hpp"

namespace emotionize {

struct BatchSummary {
  std::size_t converted = 0;
  std::size_t input_failed = 0;
  std::size_t output_failed = 0;
  std::size_t skipped = 0;     // named twice
  std::size_t not_started = 0; // interrupted run
};

[[nodiscard]] BatchSummary summarize(const BatchResult& result,
                                     const std::vector<SkippedInput>& skipped);

// "summary: 40 converted, 3 failed, 0 skipped" then one line per failed and skipped input, in
// input order (the same whatever --jobs).
void logSummary(const std::vector<std::filesystem::path>& inputs, const BatchResult& result,
                const std::vector<SkippedInput>& skipped, bool dryRun);

} // namespace emotionize
