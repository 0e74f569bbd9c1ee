#include "pipeline/output_names.hpp"

#include <array>
#include <map>
#include <string_view>
#include <system_error>
#include <utility>

namespace emotionize {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 3> kPlaceholders = {"{stem}", "{emotion}", "{ext}"};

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

Status checkOutputPlan(const std::vector<fs::path>& inputs, const std::vector<OutputPaths>& outputs,
                       const ReadFiles& configuration) {
  ReadFiles read = configuration;
  for (const fs::path& input : inputs) {
    read.add(input, "the input");
  }
  std::map<std::string, std::pair<fs::path, fs::path>> owner; // output key -> (output, input)
  for (std::size_t i = 0; i < outputs.size() && i < inputs.size(); ++i) {
    std::vector<fs::path> all = outputs[i].variants;
    all.push_back(outputs[i].report);
    for (const fs::path& output : all) {
      if (const ReadFiles::Entry* victim = read.find(output)) {
        return Error{output.string(), "this output of " + inputs[i].string() + " would overwrite " +
                                          victim->role + " " + victim->path.string() +
                                          "; choose another --name-pattern or -o/--out-dir"};
      }
      auto [it, inserted] = owner.emplace(pathKey(output), std::make_pair(output, inputs[i]));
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
