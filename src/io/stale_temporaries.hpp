#pragma once
// The temporary files of atomic writes (io/atomic_file.hpp), and cleaning up after a killed run.
//
// A temporary is named ".emotionize-<host>-<pid>-<n>.tmp": <host> is this machine's host id
// (8 hex digits, gethostid), <pid> the writing process, <n> a counter. The name is at most 48
// bytes whatever the output's name, so a long output name never makes it exceed the 255-byte
// limit. A run killed by SIGKILL between naming a temporary and renaming it leaves it behind;
// the first write of a later run into the same folder removes every such file whose host is
// this one and whose process no longer runs. Temporaries of other hosts (a shared network
// folder) and of live processes are left alone.

#include <filesystem>
#include <string>

namespace emotionize {

// ".emotionize-<host>-<pid>-<n>.tmp" for this process.
[[nodiscard]] std::string temporaryFileName(unsigned counter);

// Removes the stale temporaries in `folder`, once per folder per process (later calls for the
// same folder return at once); logs how many it removed. Errors are ignored: a file that cannot
// be removed stays, and the write goes on.
void removeStaleTemporariesOnce(const std::filesystem::path& folder);

} // namespace emotionize
