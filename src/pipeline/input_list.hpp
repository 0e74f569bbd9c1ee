#pragma once
// Turns the command line's input arguments into the batch's list of motion files.
//
// - A file is taken as given (whatever its extension: the reader reports what it cannot read,
//   and a missing file fails on its own without stopping the batch).
// - A directory is searched recursively for .bvh, .gltf, .glb, .fbx and .dae (case-insensitive).
// - "@list.txt" names a list file and "-" the list on standard input: one path per line,
//   relative paths relative to the current directory (as tar -T and response files do);
//   blank lines and lines starting with '#' are ignored; entries may be directories. A list
//   holds at most kMaxConfigFileBytes (16 MiB, core/bounded_file.hpp); a list file must be a
//   regular file.
// The result is sorted by path and free of duplicates (a file named twice is processed once
// and reported as skipped), so a batch and its shards do not depend on argument order.

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace emotionize {

struct SkippedInput {
  std::filesystem::path path;
  std::string reason;
};

struct InputList {
  std::vector<std::filesystem::path> files; // sorted, unique
  std::vector<SkippedInput> skipped;        // duplicates, by the kept file's path
  std::vector<std::filesystem::path> lists; // the @list files read (no output may replace one)
};

// Errors: an unreadable list file or directory, or no motion file at all.
[[nodiscard]] Result<InputList> collectInputs(const std::vector<std::string>& arguments,
                                              std::istream& standardInput);

// .bvh, .gltf, .glb, .fbx or .dae, case-insensitive.
[[nodiscard]] bool hasMotionExtension(const std::filesystem::path& path);

} // namespace emotionize
