#include "cli/allocator_tuning.hpp"

#include <cstdlib> // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <climits>
#include <cstdint>
#endif

namespace emotionize {

void tuneAllocatorForClips() {
#if defined(__GLIBC__)
  // Blocks up to glibc's largest mmap threshold (32 MiB on 64-bit) come from the heap, and
  // freed memory stays there for the next stage instead of going back to the kernel.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
  // Grow the main heap once by a generous pad now and ask for transparent huge pages on it: one
  // page fault per 2 MiB instead of per 4 KiB. Untouched address space costs nothing.
  constexpr int kPadBytes = 256 * 1024 * 1024;
  mallopt(M_TOP_PAD, kPadBytes);
  auto* const start = static_cast<char*>(sbrk(0));
  // Larger than what start-up left free at the top, so the heap grows (by the pad); volatile,
  // so the pair is not optimized away.
  void* volatile probe = std::malloc(1024 * 1024);
  std::free(probe);
  auto* const end = static_cast<char*>(sbrk(0));
  constexpr std::uintptr_t kHugePage = 2 * 1024 * 1024;
  const std::uintptr_t first =
      (reinterpret_cast<std::uintptr_t>(start) + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = reinterpret_cast<std::uintptr_t>(end) & ~(kHugePage - 1);
  if (last > first) {
    madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#endif
}

} // namespace emotionize
