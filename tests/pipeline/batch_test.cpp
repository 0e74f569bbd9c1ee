// The batch runner with a fake job: every file runs once, outcomes stay in input order
// whatever the number of workers, and a throwing job costs only its own file.

#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "pipeline/batch.hpp"
#include "pipeline/progress.hpp"
#include "pipeline/summary.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

class RecordingObserver final : public BatchObserver {
public:
  void batchStarted(std::size_t count) override { total = count; }
  void fileStarted(std::size_t index, const fs::path& /*input*/) override { started.insert(index); }
  void fileFinished(std::size_t index, const fs::path& /*input*/,
                    const FileOutcome& /*outcome*/) override {
    EXPECT_TRUE(started.count(index) == 1) << "finished before started: " << index;
    finished.push_back(index);
  }
  std::size_t total = 0;
  std::set<std::size_t> started;
  std::vector<std::size_t> finished;
};

std::vector<fs::path> manyInputs(int count) {
  std::vector<fs::path> inputs;
  for (int i = 0; i < count; ++i) {
    inputs.emplace_back("clip" + std::to_string(i) + ".bvh");
  }
  return inputs;
}

// Fails every third file, throws on the fifth.
FileOutcome fakeJob(std::size_t /*index*/, const fs::path& input) {
  const int n = std::stoi(input.stem().string().substr(4));
  if (n == 5) {
    throw std::runtime_error("boom");
  }
  if (n % 3 == 0) {
    return {FileOutcome::Kind::input_failed, "bad " + input.string(), {}};
  }
  return {FileOutcome::Kind::converted, "", {input.string() + ".out"}};
}

TEST(BatchTest, OutcomesAreInInputOrderWhateverTheWorkerCount) {
  const auto inputs = manyInputs(17);
  std::vector<FileOutcome> reference;
  for (int jobs : {1, 2, 4, 32}) {
    RecordingObserver observer;
    const BatchResult result = runBatch(inputs, jobs, fakeJob, observer);
    EXPECT_EQ(observer.total, inputs.size());
    EXPECT_EQ(observer.finished.size(), inputs.size()) << jobs << " jobs";
    ASSERT_EQ(result.outcomes.size(), inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      EXPECT_TRUE(result.finished[i]);
      if (reference.size() == inputs.size()) {
        EXPECT_EQ(result.outcomes[i].kind, reference[i].kind) << i;
        EXPECT_EQ(result.outcomes[i].reason, reference[i].reason) << i;
        EXPECT_EQ(result.outcomes[i].written, reference[i].written) << i;
      }
    }
    if (reference.empty()) {
      reference = result.outcomes;
    }
  }
}

TEST(BatchTest, EachFileRunsExactlyOnce) {
  const auto inputs = manyInputs(50);
  std::mutex mutex;
  std::map<fs::path, int> calls;
  RecordingObserver observer;
  (void)runBatch(
      inputs, 3,
      [&](std::size_t /*index*/, const fs::path& input) {
        std::lock_guard lock(mutex);
        ++calls[input];
        return FileOutcome{};
      },
      observer);
  ASSERT_EQ(calls.size(), inputs.size());
  for (const auto& [input, count] : calls) {
    EXPECT_EQ(count, 1) << input;
  }
}

TEST(BatchTest, ThrowingJobFailsOnlyItsFile) {
  const auto inputs = manyInputs(7);
  RecordingObserver observer;
  const BatchResult result = runBatch(inputs, 2, fakeJob, observer);
  EXPECT_EQ(result.outcomes[5].kind, FileOutcome::Kind::input_failed);
  EXPECT_EQ(result.outcomes[5].reason, "internal error: boom");
  EXPECT_EQ(result.outcomes[4].kind, FileOutcome::Kind::converted);
  const BatchSummary summary = summarize(result, {{"dup.bvh", "named more than once"}});
  // Of 0..6: 1, 2 and 4 convert; 0, 3 and 6 fail; 5 throws.
  EXPECT_EQ(summary.converted, 3U);
  EXPECT_EQ(summary.input_failed, 3U + 1U);
  EXPECT_EQ(summary.skipped, 1U);
}

TEST(ProgressTest, DurationsAreShortAndHuman) {
  EXPECT_EQ(formatDuration(0.2), "0 s");
  EXPECT_EQ(formatDuration(42.4), "42 s");
  EXPECT_EQ(formatDuration(65.0), "1:05");
  EXPECT_EQ(formatDuration(-3.0), "0 s");
}

} // namespace
} // namespace emotionize
