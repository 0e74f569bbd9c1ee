#pragma once
// The filmstrip's matched moments: the same source phase in every row. The source clip is cut
// into `count` equal slices and the middle of each is a moment (so a loop's first and last
// poses, which match, do not both appear); each row shows the output frame its time warp maps
// that source frame to (modify/speed.hpp outputFrameOf), so a slower variant's column shows
// the same step of the walk later in its own time.

#include <span>
#include <vector>

#include "modify/time_warp.hpp"

namespace emotionize {

inline constexpr int kMatchedMoments = 8;

// Source frames (fractional) of the moments of a clip of `sourceFrameCount` frames:
// (i + 0.5) / count × (sourceFrameCount - 1) for i = 0..count-1; all 0 for a single frame.
[[nodiscard]] std::vector<double> matchedSourceFrames(int sourceFrameCount,
                                                      int count = kMatchedMoments);

// The output frame (fractional) of each source frame through `warp`.
[[nodiscard]] std::vector<double> matchedOutputFrames(const TimeWarp& warp,
                                                      std::span<const double> sourceFrames);

} // namespace emotionize
