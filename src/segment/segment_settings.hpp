#pragma once
// The segmentation overrides a character file gives one animation: its own entry's settings
// where it has them, else those of the "*" entry (mapping/character_file.hpp), field by field.

#include <string>

#include "mapping/character_file.hpp"
#include "segment/segmenter.hpp"

namespace emotionize {

[[nodiscard]] SegmentOptions segmentOptionsFor(const CharacterFile& character,
                                               const std::string& animation);

} // namespace emotionize
