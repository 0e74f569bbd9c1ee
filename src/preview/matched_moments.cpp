#include "preview/matched_moments.hpp"

#include "modify/speed.hpp"

namespace emotionize {

std::vector<double> matchedSourceFrames(int sourceFrameCount, int count) {
  std::vector<double> frames;
  const double last = sourceFrameCount > 1 ? sourceFrameCount - 1 : 0.0;
  for (int i = 0; i < count; ++i) {
    frames.push_back((i + 0.5) / count * last);
  }
  return frames;
}

std::vector<double> matchedOutputFrames(const TimeWarp& warp,
                                        std::span<const double> sourceFrames) {
  std::vector<double> frames;
  for (const double frame : sourceFrames) {
    frames.push_back(outputFrameOf(warp, frame));
  }
  return frames;
}

} // namespace emotionize
