#include "modify/dense_clip.hpp"

#include <cmath>

#include "modify/speed.hpp"

namespace emotionize {

std::optional<Clip> densified(const Clip& clip) {
  if (clip.fps >= kMinClipFps || clip.frameCount() < 2) {
    return std::nullopt;
  }
  const int multiple = static_cast<int>(std::ceil(kMinClipFps / clip.fps - 1e-9));
  TimeWarp uniform;
  uniform.output_fps = clip.fps * multiple;
  uniform.source_frame.resize(static_cast<size_t>((clip.frameCount() - 1) * multiple + 1));
  for (size_t i = 0; i < uniform.source_frame.size(); ++i) {
    uniform.source_frame[i] = static_cast<double>(i) / multiple;
  }
  uniform.source_frame.back() = clip.frameCount() - 1;
  return resampleClip(clip, uniform);
}

} // namespace emotionize
