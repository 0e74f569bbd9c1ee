#include "analysis/take.hpp"

#include <algorithm>

#include "io/motion_reader.hpp"
#include "modify/speed.hpp"
#include "segment/effector_signals.hpp"

namespace emotionize {
namespace {

// `measured` is measureClip(clip, mapping, segmentation).
TakeMeasures measuresOf(const Clip& clip, const HumanoidMapping& mapping, Segmentation segmentation,
                        const ClipMeasurements& measured) {
  TakeMeasures take{std::move(segmentation), measured, {}, {}};
  const int effector = mapping.joint(take.segmentation.main_effector);
  if (effector < 0) {
    return take;
  }
  const std::vector<glm::vec3> path = bodyTrack(clip, mapping, effector);
  for (const Period& period : take.segmentation.periods) {
    double length = 0.0;
    double peak = 0.0;
    for (int k = period.start_frame + 1; k <= period.end_frame; ++k) {
      const double step = glm::distance(path[k], path[k - 1]);
      length += step;
      peak = std::max(peak, step * clip.fps);
    }
    const int frames = period.end_frame - period.start_frame;
    take.period_mean_speed.push_back(frames > 0 ? length * clip.fps / frames : 0.0);
    take.period_peak_speed.push_back(peak);
  }
  return take;
}

} // namespace

Result<Take> loadTake(const std::filesystem::path& path, std::optional<Role> mainEffector) {
  Result<MotionFile> file = readMotionFile(path, ReadOptions{});
  if (!file) {
    return file.error();
  }
  if (file->clips.empty()) {
    return Error{path.string(), "has no animation to analyze"};
  }
  Result<PreparedClip> prepared = prepareClip(std::move(file->clips.front()), MappingOverrides{},
                                              SegmentOptions{mainEffector, {}});
  if (!prepared) {
    return Error{path.string(), prepared.error().message()};
  }
  const PreparedClip& p = *prepared;
  TakeMeasures measures = measuresOf(p.clip(), p.mapping(), p.segmentation(), p.measured());
  return Take{path, std::move(prepared.value()), std::move(measures)};
}

TakeMeasures measureOutput(const Take& source, const Clip& output, const TimeWarp& warp) {
  const HumanoidMapping& mapping = source.prepared.mapping();
  Segmentation segmentation = warpSegmentation(source.prepared.segmentation(), warp);
  const ClipMeasurements measured = measureClip(output, mapping, segmentation);
  return measuresOf(output, mapping, std::move(segmentation), measured);
}

} // namespace emotionize
