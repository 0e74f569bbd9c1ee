#include "io/stale_temporaries.hpp"

#include <cerrno>
#include <cstdio>
#include <mutex>
#include <optional>
#include <set>
#include <system_error>

#include <signal.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

namespace emotionize {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPrefix = ".emotionize-";
constexpr std::string_view kSuffix = ".tmp";

std::string hostTag() {
  char tag[16];
  std::snprintf(tag, sizeof tag, "%08lx", static_cast<unsigned long>(::gethostid()) & 0xffffffffUL);
  return tag;
}

// The pid in a temporary's name when it is one of this host's, else nothing.
std::optional<long> ownHostPid(const std::string& name, const std::string& host) {
  if (name.size() <= kPrefix.size() + kSuffix.size() || name.rfind(kPrefix, 0) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
    return std::nullopt;
  }
  const std::string middle =
      name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  // <host>-<pid>-<n>
  const std::size_t first = middle.find('-');
  const std::size_t second = first == std::string::npos ? first : middle.find('-', first + 1);
  if (second == std::string::npos || middle.substr(0, first) != host) {
    return std::nullopt;
  }
  const std::string pid = middle.substr(first + 1, second - first - 1);
  const std::string counter = middle.substr(second + 1);
  const auto digits = [](const std::string& text) {
    return !text.empty() && text.size() <= 10 &&
           text.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(pid) || !digits(counter)) {
    return std::nullopt;
  }
  return std::stol(pid);
}

bool processGone(long pid) {
  return pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

} // namespace

std::string temporaryFileName(unsigned counter) {
  static const std::string host = hostTag();
  return std::string(kPrefix) + host + "-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter) + std::string(kSuffix);
}

void removeStaleTemporariesOnce(const fs::path& folder) {
  static std::mutex mutex;
  static std::set<std::string> done;
  std::error_code error;
  const std::string key = fs::weakly_canonical(folder, error).string();
  {
    std::lock_guard lock(mutex);
    if (!done.insert(error ? folder.string() : key).second) {
      return;
    }
  }
  const std::string host = hostTag();
  int removed = 0;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const std::optional<long> pid = ownHostPid(name, host);
    std::error_code ignored;
    if (pid && processGone(*pid) && it->is_regular_file(ignored) &&
        fs::remove(it->path(), ignored)) {
      ++removed;
    }
  }
  if (removed > 0) {
    spdlog::info("{}: removed {} stale temporary file{} (.emotionize-*.tmp) left by a killed run",
                 folder.string(), removed, removed == 1 ? "" : "s");
  }
}

} // namespace emotionize
