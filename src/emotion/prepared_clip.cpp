#include "emotion/prepared_clip.hpp"

#include <utility>

namespace emotionize {

PreparedClip::PreparedClip(Clip clip, HumanoidMapping mapping, Segmentation segmentation)
    : clip_(std::move(clip)), mapping_(std::move(mapping)), segmentation_(std::move(segmentation)),
      measured_(measureClip(clip_, mapping_, segmentation_)) {}

Result<PreparedClip> PreparedClip::fromValidClip(Clip clip, HumanoidMapping mapping,
                                                 Segmentation segmentation) {
  if (Status tiled = checkTiling(segmentation, clip.frameCount()); !tiled) {
    return tiled.error();
  }
  return PreparedClip(std::move(clip), std::move(mapping), std::move(segmentation));
}

Result<PreparedClip> prepareClip(Clip clip, HumanoidMapping mapping, Segmentation segmentation) {
  if (const auto problem = clip.validate()) {
    return Error{clip.name, *problem};
  }
  return PreparedClip::fromValidClip(std::move(clip), std::move(mapping), std::move(segmentation));
}

Result<PreparedClip> prepareClip(Clip clip, const MappingOverrides& overrides,
                                 const SegmentOptions& options) {
  if (const auto problem = clip.validate()) {
    return Error{clip.name, *problem};
  }
  Result<HumanoidMapping> mapping = mapHumanoid(clip, overrides);
  if (!mapping) {
    return mapping.error();
  }
  Segmentation segmentation = segmentClip(clip, *mapping, options);
  return PreparedClip::fromValidClip(std::move(clip), std::move(mapping.value()),
                                     std::move(segmentation));
}

} // namespace emotionize
