#include "analysis/take.hpp"

#include <algorithm>

#include "io/motion_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "modify/speed.hpp"
#include "segment/effector_signals.hpp"
#include "segment/segmenter.hpp"

namespace emotionize {
namespace {

void measure(Take& take) {
  take.measured = measureClip(take.clip, take.mapping, take.segmentation);
  const int effector = take.mapping.joint(take.segmentation.main_effector);
  if (effector < 0) {
    return;
  }
  const std::vector<glm::vec3> path = bodyTrack(take.clip, take.mapping, effector);
  for (const Period& period : take.segmentation.periods) {
    double length = 0.0;
    double peak = 0.0;
    for (int k = period.start_frame + 1; k <= period.end_frame; ++k) {
      const double step = glm::distance(path[k], path[k - 1]);
      length += step;
      peak = std::max(peak, step * take.clip.fps);
    }
    const int frames = period.end_frame - period.start_frame;
    take.period_mean_speed.push_back(frames > 0 ? length * take.clip.fps / frames : 0.0);
    take.period_peak_speed.push_back(peak);
  }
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
  Clip& clip = file->clips.front();
  Result<HumanoidMapping> mapping = mapHumanoid(clip, MappingOverrides{});
  if (!mapping) {
    return Error{path.string(), mapping.error().message()};
  }
  Take take{path, std::move(clip), std::move(mapping.value()), {}, {}, {}, {}};
  take.segmentation = segmentClip(take.clip, take.mapping, SegmentOptions{mainEffector, {}});
  measure(take);
  return take;
}

Take outputTake(const Take& source, Clip clip, const TimeWarp& warp) {
  Take take{
      {}, std::move(clip), source.mapping, warpSegmentation(source.segmentation, warp), {}, {}, {}};
  measure(take);
  return take;
}

} // namespace emotionize
