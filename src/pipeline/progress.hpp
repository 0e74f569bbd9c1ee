#pragma once
// Progress of a batch on standard error, through the default spdlog logger.
// - live: one status line redrawn in place (files done / total, current file, time left),
//   for a terminal; results of failed files are logged above it.
// - lines: one log line per finished file (converted at info, failed at error), for logs.
// - silent: failed files only (--quiet).
// Time left is the mean time per finished file times the files not yet finished, divided over
// the workers by the measured rate itself (so it needs no knowledge of --jobs).

#include <chrono>
#include <cstddef>
#include <string>

#include "pipeline/batch.hpp"

namespace emotionize {

enum class ProgressStyle { live, lines, silent };

class ProgressReporter final : public BatchObserver {
public:
  explicit ProgressReporter(ProgressStyle style);
  ~ProgressReporter() override;
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;
  ProgressReporter(ProgressReporter&&) = delete;
  ProgressReporter& operator=(ProgressReporter&&) = delete;

  void batchStarted(std::size_t total) override;
  void fileStarted(std::size_t index, const std::filesystem::path& input) override;
  void fileFinished(std::size_t index, const std::filesystem::path& input,
                    const FileOutcome& outcome) override;

private:
  void drawStatus(const std::filesystem::path& current);
  void clearStatus();

  ProgressStyle style_;
  std::size_t total_ = 0;
  std::size_t done_ = 0;
  bool statusShown_ = false;
  std::chrono::steady_clock::time_point start_;
};

// "1:05" / "12 s": a short human duration.
[[nodiscard]] std::string formatDuration(double seconds);

} // namespace emotionize
