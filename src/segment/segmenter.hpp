#pragma once
// Segments one clip: chooses the main end effector, finds its periods and the foot contacts.
// Never fails: a clip without clear structure (or with one frame) gets one period covering it.
// The result follows the invariants of segment/segmentation.hpp.

#include <optional>
#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// Per-animation overrides, from the character file.
struct SegmentOptions {
  // The end effector whose direction changes delimit the periods. When absent, or naming a
  // role the mapping does not have, the mapped hand, foot or head with the longest
  // body-relative path is chosen.
  std::optional<Role> main_effector;
  // Period boundaries in seconds of the clip's time (as the report gives them: the first frame
  // is at clip.start_time_s, 0 for BVH); when not empty they replace the
  // automatic ones (rounded to the nearest frame; values outside the clip or repeating a frame
  // are ignored). Categories and measures are still computed.
  std::vector<double> boundaries_s;
};

// The roles considered for the main end effector, in order of preference on ties.
[[nodiscard]] const std::vector<Role>& effectorCandidates();

[[nodiscard]] Segmentation segmentClip(const Clip& clip, const HumanoidMapping& mapping,
                                       const SegmentOptions& options);

} // namespace emotionize
