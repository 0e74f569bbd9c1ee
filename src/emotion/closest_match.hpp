#pragma once
// "Did you mean ...?" for misspelt keys and names: the candidate nearest to a word by edit
// distance (case-insensitive), when it is near enough to be a plausible typo or a prefix.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace emotionize {

[[nodiscard]] std::optional<std::string> closestMatch(std::string_view word,
                                                      const std::vector<std::string>& candidates);

} // namespace emotionize
