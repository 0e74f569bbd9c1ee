#include "pipeline/output_names.hpp"

#include <array>
#include <map>
#include <string_view>
#include <system_error>
#include <utility>

#include "pipeline/name_pattern.hpp"

namespace emotionize {

namespace fs = std::filesystem;

Status checkNamePattern(const std::string& pattern) {
  if (pattern.find('/') != std::string::npos || pattern.find('\\') != std::string::npos) {
    return Error{"--name-pattern", "'" + pattern +
                                       "' holds a path separator; a pattern names a file, use "
                                       "-o/--out-dir for the folder"};
  }
  constexpr std::array<Placeholder, 3> kKnown = {
      Placeholder{"{stem}", ""}, Placeholder{"{emotion}", ""}, Placeholder{"{ext}", ""}};
  return checkPattern(pattern, kKnown, "--name-pattern");
}

std::string expandNamePattern(const std::string& pattern, const std::string& stem,
                              const std::string& emotion, const std::string& extension) {
  const std::array<Placeholder, 3> values = {Placeholder{"{stem}", stem},
                                             Placeholder{"{emotion}", emotion},
                                             Placeholder{"{ext}", extension}};
  return expandPattern(pattern, values);
}

OutputPaths outputPathsFor(const fs::path& input, const std::vector<std::string>& emotions,
                           const std::string& extension, const OutputNaming& naming) {
  const fs::path folder = naming.out_dir.empty() ? input.parent_path() : naming.out_dir;
  const std::string stem = input.stem().string();
  OutputPaths paths;
  if (naming.combine) {
    paths.variants.push_back(folder / (stem + ".emotions." + extension));
  }
  for (const std::string& emotion : naming.combine ? std::vector<std::string>{} : emotions) {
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
