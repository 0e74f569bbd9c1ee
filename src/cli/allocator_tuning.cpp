#include "cli/allocator_tuning.hpp"

#include <cstdlib> // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace emotionize {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // glibc's largest mmap threshold on 64-bit systems (larger values are refused); above any
  // buffer of all but hour-long clips.
  constexpr int kLargeBytes = 32 * 1024 * 1024;
  mallopt(M_MMAP_THRESHOLD, kLargeBytes);
  mallopt(M_TRIM_THRESHOLD, kLargeBytes);
#endif
}

} // namespace emotionize
