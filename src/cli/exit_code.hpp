#pragma once
// Process exit codes, documented in the README. Only the CLI turns results into these.

namespace emotionize {

enum ExitCode : int {
  kExitSuccess = 0,      // every input succeeded
  kExitUsage = 1,        // usage or configuration error, found before any work
  kExitInputFailed = 2,  // some inputs failed (unreadable, not humanoid, ...)
  kExitOutputFailed = 3, // some outputs could not be written
};

} // namespace emotionize
