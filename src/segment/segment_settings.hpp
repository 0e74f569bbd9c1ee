#pragma once
// The segmentation overrides a character file gives one animation (its merged settings,
// mapping/character_file.hpp settingsFor): main end effector and period boundaries.

#include "mapping/character_file.hpp"
#include "segment/segmenter.hpp"

namespace emotionize {

[[nodiscard]] SegmentOptions segmentOptionsFor(const AnimationSettings& settings);

} // namespace emotionize
