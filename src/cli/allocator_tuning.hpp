#pragma once
// Process-wide allocator settings for emotionize's workload.

namespace emotionize {

// Every stage of the pipeline allocates clip-sized buffers (megabytes) and frees them again.
// glibc hands blocks that large to mmap and back to the kernel on free, so each stage faulted
// in freshly zeroed pages: a fifth of the CPU time of a three-emotion conversion. This keeps
// freed memory in the heap for the next stage instead. No effect on other C libraries.
void keepFreedMemoryForReuse();

} // namespace emotionize
