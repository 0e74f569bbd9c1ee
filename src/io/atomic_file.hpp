#pragma once
// Writing a whole file so that readers only ever see the old content or the complete new one.
//
// The bytes go to an unnamed temporary file in the target's folder (Linux O_TMPFILE; a hidden
// named one where the file system lacks it), which is then named and renamed over `path`.
// Temporary names are short and recognisable (".emotionize-<host>-<pid>-<n>.tmp",
// io/stale_temporaries.hpp); the first write into a folder removes the ones a killed run of
// this tool on this host left there. A failed, interrupted or killed write leaves no partial file
// under `path` (and, with O_TMPFILE, no temporary file either; a named temporary exists only
// between naming and rename); an existing file at `path` is replaced atomically. The folder must
// exist. Errors name the path and the system's reason. Not flushed to disk (no fsync): that guards
// against power loss, not against interrupted runs, and would cost a disk flush per output in
// batches of hundreds.

#include <filesystem>
#include <span>

#include "core/result.hpp"

namespace emotionize {

Status writeFileAtomically(const std::filesystem::path& path, std::span<const unsigned char> bytes);

} // namespace emotionize
