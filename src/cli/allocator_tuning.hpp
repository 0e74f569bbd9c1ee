#pragma once
// Process-wide allocator settings for emotionize's workload.

namespace emotionize {

// Every stage of the pipeline allocates clip-sized buffers (megabytes) and frees them again.
// With glibc's defaults, blocks that large go to mmap and back to the kernel on free, so each
// stage faulted in freshly zeroed 4 KiB pages, and page faults are dear (more so in virtual
// machines): they were a third of the CPU time of a conversion. On glibc this keeps freed
// memory in one heap for reuse and backs the heap with transparent huge pages where the
// system allows them on request (its "madvise" mode). Elsewhere it does nothing.
// Call once, first thing in main(), before any thread starts.
void tuneAllocatorForClips();

} // namespace emotionize
