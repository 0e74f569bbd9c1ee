#pragma once
// Where the outputs of one input go, and the checks that keep a batch from losing data.
//
// Variant names come from a pattern with the placeholders {stem} (the input's file name
// without extension), {emotion} (the emotion's name) and {ext} ("glb" or "gltf"); the default
// is "{stem}.{emotion}.{ext}". The report is "{stem}.report.json". Outputs go next to the
// input, or into out_dir when set. A pattern is a file name: it cannot hold a path separator.
// With `combine` (--combine) every emotion goes into one file, "{stem}.emotions.{ext}", the only
// entry of OutputPaths::variants.

#include <filesystem>
#include <string>
#include <vector>

#include "core/file_identity.hpp"
#include "core/result.hpp"

namespace emotionize {

inline constexpr const char* kDefaultNamePattern = "{stem}.{emotion}.{ext}";

struct OutputNaming {
  std::string pattern = kDefaultNamePattern;
  std::filesystem::path out_dir; // empty = next to each input
  bool combine = false;
};

struct OutputPaths {
  std::vector<std::filesystem::path> variants; // one per emotion, in the order given (combine: one)
  std::filesystem::path report;
};

// Unknown placeholders, unbalanced braces, separators and empty patterns are errors.
[[nodiscard]] Status checkNamePattern(const std::string& pattern);

[[nodiscard]] std::string expandNamePattern(const std::string& pattern, const std::string& stem,
                                            const std::string& emotion,
                                            const std::string& extension);

[[nodiscard]] OutputPaths outputPathsFor(const std::filesystem::path& input,
                                         const std::vector<std::string>& emotions,
                                         const std::string& extension, const OutputNaming& naming);

// An error when an output would overwrite any input of the batch or any other file the run
// reads (`configuration`: profiles, mapping and character files, lists; same file as decided
// by core/file_identity.hpp), or two outputs of the batch would share a path; the message names
// both.
[[nodiscard]] Status checkOutputPlan(const std::vector<std::filesystem::path>& inputs,
                                     const std::vector<OutputPaths>& outputs,
                                     const ReadFiles& configuration = ReadFiles{});

} // namespace emotionize
