#include "pipeline/output_names.hpp"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>
#include <utility>

#include <sys/stat.h>

namespace emotionize {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 3> kPlaceholders = {"{stem}", "{emotion}", "{ext}"};

// One spelling per file: absolute and normalized, so "a/../b.glb" and "b.glb" collide.
std::string pathKey(const fs::path& path) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(path, error);
  return (error ? fs::absolute(path).lexically_normal() : canonical).generic_string();
}

// Device and inode of an existing file, so a hard or symbolic link to an input is caught.
std::optional<std::pair<dev_t, ino_t>> fileIdentity(const fs::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return std::nullopt;
  }
  return std::make_pair(info.st_dev, info.st_ino);
}

} // namespace

Status checkNamePattern(const std::string& pattern) {
  const Error bad{"--name-pattern", ""};
  if (pattern.empty()) {
    return Error{bad.where, "the name pattern is empty"};
  }
  if (pattern.find('/') != std::string::npos || pattern.find('\\') != std::string::npos) {
    return Error{bad.where, "'" + pattern +
                                "' holds a path separator; a pattern names a file, use "
                                "-o/--out-dir for the folder"};
  }
  for (std::size_t at = 0; at < pattern.size(); ++at) {
    if (pattern[at] == '}') {
      return Error{bad.where,
                   "'" + pattern + "': unmatched '}' at column " + std::to_string(at + 1)};
    }
    if (pattern[at] != '{') {
      continue;
    }
    const std::size_t close = pattern.find('}', at);
    const std::string placeholder =
        close == std::string::npos ? pattern.substr(at) : pattern.substr(at, close - at + 1);
    bool known = false;
    for (std::string_view candidate : kPlaceholders) {
      known = known || placeholder == candidate;
    }
    if (!known) {
      return Error{bad.where, "'" + pattern + "': unknown placeholder '" + placeholder +
                                  "' (expected {stem}, {emotion} or {ext})"};
    }
    at = close;
  }
  return {};
}

std::string expandNamePattern(const std::string& pattern, const std::string& stem,
                              const std::string& emotion, const std::string& extension) {
  const std::array<std::string_view, 3> values = {stem, emotion, extension};
  std::string out;
  for (std::size_t at = 0; at < pattern.size();) {
    bool replaced = false;
    for (std::size_t i = 0; i < kPlaceholders.size() && !replaced; ++i) {
      if (pattern.compare(at, kPlaceholders[i].size(), kPlaceholders[i]) == 0) {
        out += values[i];
        at += kPlaceholders[i].size();
        replaced = true;
      }
    }
    if (!replaced) {
      out += pattern[at++];
    }
  }
  return out;
}

OutputPaths outputPathsFor(const fs::path& input, const std::vector<std::string>& emotions,
                           const std::string& extension, const OutputNaming& naming) {
  const fs::path folder = naming.out_dir.empty() ? input.parent_path() : naming.out_dir;
  const std::string stem = input.stem().string();
  OutputPaths paths;
  for (const std::string& emotion : emotions) {
    paths.variants.push_back(folder / expandNamePattern(naming.pattern, stem, emotion, extension));
  }
  paths.report = folder / (stem + ".report.json");
  return paths;
}

Status checkOutputPlan(const std::vector<fs::path>& inputs,
                       const std::vector<OutputPaths>& outputs) {
  std::map<std::string, fs::path> inputByKey;
  std::map<std::pair<dev_t, ino_t>, fs::path> inputById;
  for (const fs::path& input : inputs) {
    inputByKey.emplace(pathKey(input), input);
    if (auto id = fileIdentity(input)) {
      inputById.emplace(*id, input);
    }
  }
  std::map<std::string, std::pair<fs::path, fs::path>> owner; // output key -> (output, input)
  for (std::size_t i = 0; i < outputs.size() && i < inputs.size(); ++i) {
    std::vector<fs::path> all = outputs[i].variants;
    all.push_back(outputs[i].report);
    for (const fs::path& output : all) {
      const std::string key = pathKey(output);
      auto input = inputByKey.find(key);
      std::optional<std::pair<dev_t, ino_t>> id = fileIdentity(output);
      auto linked = id ? inputById.find(*id) : inputById.end();
      if (input != inputByKey.end() || linked != inputById.end()) {
        const fs::path& victim = input != inputByKey.end() ? input->second : linked->second;
        return Error{output.string(), "this output of " + inputs[i].string() +
                                          " would overwrite the input " + victim.string() +
                                          "; choose another --name-pattern or -o/--out-dir"};
      }
      auto [it, inserted] = owner.emplace(key, std::make_pair(output, inputs[i]));
      if (!inserted) {
        return Error{output.string(),
                     "two outputs would share this path (from " + it->second.second.string() +
                         " and " + inputs[i].string() +
                         "); use a --name-pattern with {stem} and {emotion}, or separate runs"};
      }
    }
  }
  return {};
}

} // namespace emotionize
