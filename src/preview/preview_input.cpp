#include "preview/preview_input.hpp"

namespace emotionize {

TimeWarp identityWarp(const Clip& clip) {
  TimeWarp warp;
  warp.output_fps = clip.fps;
  for (int k = 0; k < clip.frameCount(); ++k) {
    warp.source_frame.push_back(k);
  }
  return warp;
}

} // namespace emotionize
