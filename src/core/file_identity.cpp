#include "core/file_identity.hpp"

#include <optional>
#include <system_error>

#include <sys/stat.h>

namespace emotionize {
namespace {

namespace fs = std::filesystem;

std::optional<std::pair<unsigned long long, unsigned long long>> inodeOf(const fs::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return std::nullopt;
  }
  return std::make_pair(static_cast<unsigned long long>(info.st_dev),
                        static_cast<unsigned long long>(info.st_ino));
}

} // namespace

std::string pathKey(const fs::path& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  if (!error) {
    return canonical.generic_string();
  }
  const fs::path absolute = fs::absolute(path, error);
  return (error ? path : absolute).lexically_normal().generic_string();
}

bool sameFile(const fs::path& a, const fs::path& b) {
  const auto first = inodeOf(a);
  const auto second = inodeOf(b);
  if (first && second) {
    return *first == *second;
  }
  return pathKey(a) == pathKey(b);
}

void ReadFiles::add(const fs::path& path, std::string role) {
  const Entry entry{path, std::move(role)};
  by_path_.emplace(pathKey(path), entry);
  if (const auto inode = inodeOf(path)) {
    by_inode_.emplace(*inode, entry);
  }
}

const ReadFiles::Entry* ReadFiles::find(const fs::path& path) const {
  if (const auto inode = inodeOf(path)) {
    if (const auto it = by_inode_.find(*inode); it != by_inode_.end()) {
      return &it->second;
    }
  }
  const auto it = by_path_.find(pathKey(path));
  return it == by_path_.end() ? nullptr : &it->second;
}

Status ReadFiles::checkOutput(const fs::path& output, std::string_view hint) const {
  const Entry* read = find(output);
  if (read == nullptr) {
    return {};
  }
  return Error{output.string(), "would overwrite " + read->role + " " + read->path.string() +
                                    (hint.empty() ? "" : "; " + std::string(hint))};
}

Status ReadFiles::claimOutputs(std::initializer_list<fs::path> outputs, std::string_view hint) {
  for (const fs::path& output : outputs) {
    if (output.empty()) {
      continue;
    }
    if (Status free = checkOutput(output, hint); !free) {
      return free;
    }
    add(output, "the other output");
  }
  return {};
}

} // namespace emotionize
