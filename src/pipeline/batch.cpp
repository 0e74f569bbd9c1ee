#include "pipeline/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include <spdlog/spdlog.h>

#include "pipeline/interrupt.hpp"

namespace emotionize {

int defaultJobCount() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

BatchResult runBatch(const std::vector<std::filesystem::path>& inputs, int jobs, const FileJob& job,
                     BatchObserver& observer) {
  BatchResult result;
  result.outcomes.resize(inputs.size());
  result.finished.assign(inputs.size(), false);
  observer.batchStarted(inputs.size());

  std::atomic<std::size_t> next{0};
  std::mutex observerMutex;
  auto worker = [&]() {
    for (std::size_t i = next++; i < inputs.size() && !interruptRequested(); i = next++) {
      {
        std::lock_guard lock(observerMutex);
        observer.fileStarted(i, inputs[i]);
      }
      FileOutcome outcome;
      // A thread must not let an exception escape (that would end the whole process);
      // our modules return errors as values, so this only catches allocation failures.
      try {
        outcome = job(i, inputs[i]);
      } catch (const std::exception& e) {
        outcome = {FileOutcome::Kind::input_failed, std::string("internal error: ") + e.what(), {}};
      }
      std::lock_guard lock(observerMutex);
      result.outcomes[i] = std::move(outcome);
      result.finished[i] = true;
      observer.fileFinished(i, inputs[i], result.outcomes[i]);
    }
  };

  const int workers = std::min(jobs < 1 ? defaultJobCount() : jobs,
                               static_cast<int>(std::max<std::size_t>(1, inputs.size())));
  if (workers == 1) {
    worker();
    return result;
  }
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error& e) { // a task limit: go on with the workers there are
      spdlog::warn("started {} of {} parallel jobs: {}", threads.size(), workers, e.what());
      break;
    }
  }
  if (threads.empty()) {
    worker();
  }
  for (std::thread& thread : threads) {
    thread.join();
  }
  return result;
}

} // namespace emotionize
