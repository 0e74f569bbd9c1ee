#pragma once
// When the constraint pass holds something: an interval of output frames (mapped from source
// frames through the time warp) and the weight that fades the hold in before it and out after
// it, so the correction never pops.

#include "modify/time_warp.hpp"

namespace emotionize {

// Output frames first..last, inclusive; first > last when empty.
struct OutputInterval {
  int first = 0;
  int last = -1;
  [[nodiscard]] bool empty() const { return first > last; }
};

// The output frames that show source frames in [first_source, last_source] (fractional source
// frames); empty when the warp shows none of them.
[[nodiscard]] OutputInterval outputFramesOf(double first_source, double last_source,
                                            const TimeWarp& warp);

// 1 inside the interval; outside it a smoothstep from 1 down to 0 over `blend_frames` frames
// (the frame `blend_frames + 1` away has weight 0); 0 for an empty interval.
[[nodiscard]] float holdWeight(int frame, const OutputInterval& interval, int blend_frames);

} // namespace emotionize
