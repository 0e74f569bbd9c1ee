#include "cli/standard_descriptors.hpp"

#include <cerrno>

#include <fcntl.h>
#include <unistd.h>

namespace emotionize {

void openClosedStandardDescriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) {
      continue;
    }
    // open() returns the lowest free descriptor, which is `fd`; if it cannot, the process
    // has no safe way to report anything, so it stops before writing a file.
    if (::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY) != fd) {
      _exit(125);
    }
  }
}

} // namespace emotionize
