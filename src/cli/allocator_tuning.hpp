#pragma once
// Process-wide allocator settings for emotionize's workload.

namespace emotionize {

// Every stage of the pipeline allocates clip-sized buffers (megabytes) and frees them again.
// With glibc's defaults, blocks that large go to mmap and back to the kernel on free, so each
// stage faulted in freshly zeroed 4 KiB pages, and page faults are dear (more so in virtual
// machines): they took half the CPU time of a conversion. On glibc this keeps freed memory in
// the heaps for reuse and backs the main thread's heap with transparent huge pages where the
// system allows them on request (its "madvise" mode, or "always"). A single file runs on the
// main thread; batch workers (--jobs > 1) keep arenas of their own, without huge pages, since
// sharing one heap made them wait for its lock. Elsewhere it does nothing.
// Call once, first thing in main(), before any thread starts.
void tuneAllocatorForClips();

} // namespace emotionize
