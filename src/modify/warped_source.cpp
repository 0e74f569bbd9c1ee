#include "modify/warped_source.hpp"

#include "core/pose.hpp"

namespace emotionize {

WarpedSource sampleWarpedSource(const Clip& source, const TimeWarp& warp) {
  WarpedSource out;
  out.local.resize(warp.source_frame.size());
  out.model.resize(warp.source_frame.size());
  for (size_t k = 0; k < warp.source_frame.size(); ++k) {
    sampleLocalPose(source, warp.source_frame[k], out.local[k]);
    localToModel(source.skeleton, out.local[k], out.model[k]);
  }
  return out;
}

} // namespace emotionize
