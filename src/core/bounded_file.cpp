#include "core/bounded_file.hpp"

#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace emotionize {
namespace {

std::string fileTypeName(mode_t mode) {
  if (S_ISDIR(mode)) {
    return "a folder";
  }
  if (S_ISFIFO(mode)) {
    return "a FIFO";
  }
  if (S_ISCHR(mode)) {
    return "a character device";
  }
  if (S_ISBLK(mode)) {
    return "a block device";
  }
  if (S_ISSOCK(mode)) {
    return "a socket";
  }
  return "not a regular file";
}

class Descriptor {
public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  [[nodiscard]] int get() const { return fd_; }

private:
  int fd_;
};

// Up to `size` bytes; fewer only at the end of the file.
Result<std::size_t> readUpTo(int fd, char* out, std::size_t size, const std::string& where) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, out + done, size - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return Error{where, std::string("cannot read the file: ") + std::strerror(errno)};
    }
    if (n == 0) {
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  return done;
}

} // namespace

Result<FileBytes> readBoundedFile(const std::filesystem::path& path, std::uintmax_t limit,
                                  std::string_view kind) {
  const std::string where = path.string();
  // Non-blocking: opening a FIFO for reading would otherwise wait for a writer.
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    return Error{where, std::string("cannot open the file: ") + std::strerror(errno)};
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) {
    return Error{where, std::string("cannot read the file: ") + std::strerror(errno)};
  }
  if (!S_ISREG(info.st_mode)) {
    return Error{where, "expected a regular file, found " + fileTypeName(info.st_mode)};
  }
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > limit) {
    return Error{where, "expected " + std::string(kind) + " of at most " + std::to_string(limit) +
                            " bytes, found " + std::to_string(size)};
  }
  FileBytes file;
  file.size = static_cast<std::size_t>(size);
  // One byte more than the size, to see a file that grew since fstat.
  file.data = std::make_unique_for_overwrite<char[]>(file.size + 1);
  Result<std::size_t> read = readUpTo(fd.get(), file.data.get(), file.size + 1, where);
  if (!read) {
    return read.error();
  }
  if (*read != file.size) {
    return Error{where, "the file changed while it was read (" + std::to_string(file.size) +
                            " bytes when opened, " +
                            (*read > file.size ? "more" : std::to_string(*read)) + " read)"};
  }
  return file;
}

} // namespace emotionize
