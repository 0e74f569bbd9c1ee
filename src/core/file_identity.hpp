#pragma once
// Whether a path names a file the command reads: the one home of "is this the same file", so
// that no output of any command (variants, reports, mapping files, profiles, tables) ever
// replaces an input or a configuration file.
//
// Two paths name the same file when both exist and share device and inode (so a hard or
// symbolic link to an input is caught), or else when their absolute, normalized paths with
// symbolic links resolved (std::filesystem::weakly_canonical) are equal (so "a/../b.glb" and
// "b.glb" collide before either exists).

#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "core/result.hpp"

namespace emotionize {

[[nodiscard]] bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// The absolute, normalized spelling with symbolic links resolved: equal for two spellings of
// one path ("a/../b.glb" and "b.glb"), whether or not the file exists.
[[nodiscard]] std::string pathKey(const std::filesystem::path& path);

// The files a command reads, each with the role it plays ("the input", "the mapping file").
// Lookups are logarithmic, so a batch of thousands checks its outputs in n log n.
class ReadFiles {
public:
  struct Entry {
    std::filesystem::path path;
    std::string role;
  };

  void add(const std::filesystem::path& path, std::string role);
  // The file `path` names, or null.
  [[nodiscard]] const Entry* find(const std::filesystem::path& path) const;
  // An Error at `output` when it names a file read: "<output>: would overwrite the input
  // walk.bvh; <hint>".
  [[nodiscard]] Status checkOutput(const std::filesystem::path& output,
                                   std::string_view hint) const;
  // checkOutput for each non-empty path of `outputs` in turn, each then added as "the other
  // output", so two outputs of one command cannot name one file either.
  [[nodiscard]] Status claimOutputs(std::initializer_list<std::filesystem::path> outputs,
                                    std::string_view hint);

private:
  std::map<std::string, Entry> by_path_;
  std::map<std::pair<unsigned long long, unsigned long long>, Entry> by_inode_;
};

} // namespace emotionize
