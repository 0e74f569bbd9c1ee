#pragma once
// Runs one job per input file on a pool of worker threads. Every file is independent: a job
// that fails (or throws) costs only its own file. Outcomes are stored by input index, so the
// summary and every output are the same whatever the number of workers. After an interrupt
// (pipeline/interrupt.hpp) no further file is started. When fewer threads can be started than
// asked (a task limit), the batch runs on those it got, or on the calling thread, and logs a
// warning.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace emotionize {

struct FileOutcome {
  enum class Kind { converted, input_failed, output_failed };
  Kind kind = Kind::converted;
  std::string reason;                         // for failures: "walk.bvh:14:9: expected ..."
  std::vector<std::filesystem::path> written; // outputs written (or, in a dry run, planned)
};

// Called with the input's index in the batch and its path.
using FileJob = std::function<FileOutcome(std::size_t index, const std::filesystem::path& input)>;

// Told about progress; calls are serialized (never two at once), from worker threads.
class BatchObserver {
public:
  virtual ~BatchObserver() = default;
  virtual void batchStarted(std::size_t total) = 0;
  virtual void fileStarted(std::size_t index, const std::filesystem::path& input) = 0;
  virtual void fileFinished(std::size_t index, const std::filesystem::path& input,
                            const FileOutcome& outcome) = 0;
};

struct BatchResult {
  std::vector<FileOutcome> outcomes; // by input index; only the first `finished` are meaningful
  std::vector<bool> finished;        // false for files never started (interrupted run)
};

// jobs < 1 means one worker per hardware thread. Never more workers than inputs.
[[nodiscard]] BatchResult runBatch(const std::vector<std::filesystem::path>& inputs, int jobs,
                                   const FileJob& job, BatchObserver& observer);

[[nodiscard]] int defaultJobCount();

} // namespace emotionize
