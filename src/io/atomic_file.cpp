#include "io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "io/stale_temporaries.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

Error systemError(const fs::path& path, const std::string& action, int code) {
  return Error{path.string(), action + ": " + std::strerror(code)};
}

// Closes the descriptor on every path out of writeFileAtomically.
class FileDescriptor {
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  [[nodiscard]] int get() const { return fd_; }
  // Closes now, so that a failing close (a late write error) is seen.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

private:
  int fd_;
};

fs::path folderOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

// A name in the target's folder that no other writer (thread or process) picks at the same time,
// short whatever the output's name (io/stale_temporaries.hpp).
fs::path temporaryName(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return folderOf(path) / temporaryFileName(counter++);
}

Status writeAll(int fd, std::span<const unsigned char> bytes, const fs::path& path) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return systemError(path, "cannot write", errno);
    }
    written += static_cast<size_t>(n);
  }
  return {};
}

// Gives the finished anonymous file a temporary name (linkat through /proc needs no privilege,
// unlike AT_EMPTY_PATH), so that rename can replace the target in one step.
Status linkAnonymous(int fd, const fs::path& name) {
  const std::string procPath = "/proc/self/fd/" + std::to_string(fd);
  if (::linkat(AT_FDCWD, procPath.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    return systemError(name, "cannot name the temporary file", errno);
  }
  return {};
}

} // namespace

Status writeFileAtomically(const fs::path& path, std::span<const unsigned char> bytes) {
  if (path.filename().empty()) {
    return Error{path.string(), "expected a file path, got a folder"};
  }
  const fs::path folder = folderOf(path);
  removeStaleTemporariesOnce(folder);
  const fs::path temporary = temporaryName(path);

  bool anonymous = true;
  FileDescriptor fd(::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666));
  if (fd.get() < 0) {
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
      return systemError(folder, "cannot create a file in this folder", errno);
    }
    anonymous = false; // the file system has no O_TMPFILE: fall back to a named temporary
  }
  FileDescriptor named(
      anonymous ? -1 : ::open(temporary.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666));
  if (!anonymous && named.get() < 0) {
    return systemError(temporary, "cannot create the temporary file", errno);
  }
  FileDescriptor& out = anonymous ? fd : named;

  Status status = writeAll(out.get(), bytes, path);
  if (status.ok() && anonymous) {
    status = linkAnonymous(out.get(), temporary);
  }
  if (out.close() != 0 && status.ok()) {
    status = systemError(path, "cannot write", errno);
  }
  if (status.ok() && ::rename(temporary.c_str(), path.c_str()) != 0) {
    status = systemError(path, "cannot replace", errno);
  }
  if (!status.ok()) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  }
  return status;
}

} // namespace emotionize
