#include "segment/segment_settings.hpp"

namespace emotionize {

SegmentOptions segmentOptionsFor(const CharacterFile& character, const std::string& animation) {
  SegmentOptions options;
  for (const std::string& key : {std::string("*"), animation}) {
    const auto found = character.animations.find(key);
    if (found == character.animations.end()) {
      continue;
    }
    // The animation's own entry comes second, so it wins over "*".
    if (found->second.main_effector) {
      options.main_effector = found->second.main_effector;
    }
    if (!found->second.period_boundaries_s.empty()) {
      options.boundaries_s = found->second.period_boundaries_s;
    }
  }
  return options;
}

} // namespace emotionize
