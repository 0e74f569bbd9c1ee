#pragma once
// The source clip as the time warp shows it: for output frame k, the source pose at the
// (fractional) source frame warp.source_frame[k], interpolated like the speed modifier
// resamples (core/pose.hpp sampleLocalPose). This is "where the time-warped source put" every
// joint, the reference the constraint pass holds feet and effectors to.
//
// Space: local[k] are local transforms (as in a Clip), model[k] model-space transforms.

#include <vector>

#include "core/clip.hpp"
#include "modify/time_warp.hpp"

namespace emotionize {

struct WarpedSource {
  std::vector<std::vector<Transform>> local; // [output frame][joint]
  std::vector<std::vector<Transform>> model; // [output frame][joint]
};

[[nodiscard]] WarpedSource sampleWarpedSource(const Clip& source, const TimeWarp& warp);

} // namespace emotionize
