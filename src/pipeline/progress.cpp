#include "pipeline/progress.hpp"

#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

namespace emotionize {

std::string formatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  if (total < 60) {
    return std::to_string(total) + " s";
  }
  const long minutes = total / 60;
  const long rest = total % 60;
  return std::to_string(minutes) + ":" + (rest < 10 ? "0" : "") + std::to_string(rest);
}

ProgressReporter::ProgressReporter(ProgressStyle style) : style_(style) {}

ProgressReporter::~ProgressReporter() {
  clearStatus();
}

void ProgressReporter::batchStarted(std::size_t total) {
  total_ = total;
  done_ = 0;
  start_ = std::chrono::steady_clock::now();
  if (style_ == ProgressStyle::lines) {
    spdlog::info("processing {} input file{}", total, total == 1 ? "" : "s");
  }
}

void ProgressReporter::fileStarted(std::size_t /*index*/, const std::filesystem::path& input) {
  if (style_ == ProgressStyle::live) {
    drawStatus(input);
  }
  spdlog::debug("starting {}", input.string());
}

void ProgressReporter::fileFinished(std::size_t /*index*/, const std::filesystem::path& input,
                                    const FileOutcome& outcome) {
  ++done_;
  clearStatus();
  const std::string counter = "[" + std::to_string(done_) + "/" + std::to_string(total_) + "]";
  if (outcome.kind != FileOutcome::Kind::converted) {
    spdlog::error("{} failed {}: {}", counter, input.string(), outcome.reason);
  } else if (style_ == ProgressStyle::lines) {
    spdlog::info("{} converted {} ({} output{})", counter, input.string(), outcome.written.size(),
                 outcome.written.size() == 1 ? "" : "s");
  } else {
    spdlog::debug("{} converted {}", counter, input.string());
  }
  if (style_ == ProgressStyle::live && done_ < total_) {
    drawStatus(input);
  }
}

void ProgressReporter::drawStatus(const std::filesystem::path& current) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string left = "estimating time left";
  if (done_ > 0) {
    left =
        formatDuration(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_)) +
        " left";
  }
  const int percent = total_ == 0 ? 100 : static_cast<int>(100 * done_ / total_);
  std::fprintf(stderr, "\r\x1b[K[%zu/%zu] %d%%  %s  (%s)", done_, total_, percent,
               current.filename().string().c_str(), left.c_str());
  std::fflush(stderr);
  statusShown_ = true;
}

void ProgressReporter::clearStatus() {
  if (statusShown_) {
    std::fputs("\r\x1b[K", stderr);
    std::fflush(stderr);
    statusShown_ = false;
  }
}

} // namespace emotionize
