#pragma once
// Patterns with {placeholder}s, as the output file names (--name-pattern) and the animation
// names (--clip-name) use them. A placeholder is "{word}" from a fixed list; any other text is
// copied as it is.

#include <span>
#include <string>
#include <string_view>

#include "core/result.hpp"

namespace emotionize {

struct Placeholder {
  std::string_view key;   // "{stem}"
  std::string_view value; // what it expands to
};

// Unknown placeholders and unbalanced braces are errors located at `flag`, with the pattern
// and, for an unknown placeholder, the list of known ones ("expected {stem}, {emotion} or
// {ext}"). An empty pattern is an error too.
[[nodiscard]] Status checkPattern(const std::string& pattern, std::span<const Placeholder> known,
                                  const std::string& flag);

[[nodiscard]] std::string expandPattern(const std::string& pattern,
                                        std::span<const Placeholder> values);

} // namespace emotionize
