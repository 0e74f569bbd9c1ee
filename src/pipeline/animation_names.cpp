#include "pipeline/animation_names.hpp"

#include <array>

#include "pipeline/name_pattern.hpp"

namespace emotionize {

Status checkClipNamePattern(const std::string& pattern) {
  constexpr std::array<Placeholder, 3> kKnown = {
      Placeholder{"{name}", ""}, Placeholder{"{emotion}", ""}, Placeholder{"{index}", ""}};
  return checkPattern(pattern, kKnown, "--clip-name");
}

std::string inputAnimationName(const std::string& own, const std::string& stem, int index,
                               int count) {
  if (!own.empty()) {
    return own;
  }
  return count == 1 ? stem : stem + "_" + std::to_string(index);
}

std::string variantAnimationName(const std::string& pattern, const std::string& name,
                                 const std::string& emotion, int index, bool combined) {
  if (pattern.empty() && emotion == "neutral" && !combined) {
    return name;
  }
  const std::string indexText = std::to_string(index);
  const std::array<Placeholder, 3> values = {Placeholder{"{name}", name},
                                             Placeholder{"{emotion}", emotion},
                                             Placeholder{"{index}", indexText}};
  return expandPattern(pattern.empty() ? kDefaultClipName : pattern, values);
}

} // namespace emotionize
