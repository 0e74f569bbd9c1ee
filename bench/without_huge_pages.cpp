// Runs a command with transparent huge pages refused for it (prctl PR_SET_THP_DISABLE, kept
// across exec), as on a system configured with transparent_hugepage=never. bench/run-benchmarks
// times the single-clip cases through it as well, so the numbers show how much of emotionize's
// speed comes from its allocator settings (cli/allocator_tuning.hpp).
//
// Usage: without_huge_pages COMMAND [ARGUMENTS...]

#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: without_huge_pages COMMAND [ARGUMENTS...]\n", stderr);
    return 2;
  }
  if (prctl(PR_SET_THP_DISABLE, 1, 0, 0, 0) != 0) {
    std::perror("without_huge_pages: prctl");
    return 2;
  }
  execv(argv[1], argv + 1);
  std::perror("without_huge_pages: execv");
  return 2;
}
