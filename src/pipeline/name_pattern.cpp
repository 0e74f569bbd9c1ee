#include "pipeline/name_pattern.hpp"

namespace emotionize {

Status checkPattern(const std::string& pattern, std::span<const Placeholder> known,
                    const std::string& flag) {
  if (pattern.empty()) {
    return Error{flag, "the name pattern is empty"};
  }
  for (std::size_t at = 0; at < pattern.size(); ++at) {
    if (pattern[at] == '}') {
      return Error{flag, "'" + pattern + "': unmatched '}' at column " + std::to_string(at + 1)};
    }
    if (pattern[at] != '{') {
      continue;
    }
    const std::size_t close = pattern.find('}', at);
    const std::string placeholder =
        close == std::string::npos ? pattern.substr(at) : pattern.substr(at, close - at + 1);
    bool isKnown = false;
    std::string list;
    for (std::size_t i = 0; i < known.size(); ++i) {
      isKnown = isKnown || placeholder == known[i].key;
      list += (i == 0 ? "" : i + 1 == known.size() ? " or " : ", ") + std::string(known[i].key);
    }
    if (!isKnown) {
      return Error{flag, "'" + pattern + "': unknown placeholder '" + placeholder + "' (expected " +
                             list + ")"};
    }
    at = close;
  }
  return {};
}

std::string expandPattern(const std::string& pattern, std::span<const Placeholder> values) {
  std::string out;
  for (std::size_t at = 0; at < pattern.size();) {
    bool replaced = false;
    for (std::size_t i = 0; i < values.size() && !replaced; ++i) {
      if (pattern.compare(at, values[i].key.size(), values[i].key) == 0) {
        out += values[i].value;
        at += values[i].key.size();
        replaced = true;
      }
    }
    if (!replaced) {
      out += pattern[at++];
    }
  }
  return out;
}

} // namespace emotionize
