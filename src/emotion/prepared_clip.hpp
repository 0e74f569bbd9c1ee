#pragma once
// One animation made ready for the modifier chain, `segment` and `analyze`: a clip that passes
// Clip::validate(), its humanoid mapping, a segmentation that tiles its frames
// (segment/segmentation.hpp) and its measurements (emotion/measure.hpp). Only prepareClip
// makes one, after checking each, so whoever takes a PreparedClip relies on all four without
// checking again, and a clip is measured once however many emotions run over it.

#include "core/clip.hpp"
#include "core/result.hpp"
#include "emotion/measure.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "mapping/joint_mapper.hpp"
#include "segment/segmentation.hpp"
#include "segment/segmenter.hpp"

namespace emotionize {

class PreparedClip {
public:
  [[nodiscard]] const Clip& clip() const { return clip_; }
  [[nodiscard]] const HumanoidMapping& mapping() const { return mapping_; }
  [[nodiscard]] const Segmentation& segmentation() const { return segmentation_; }
  [[nodiscard]] const ClipMeasurements& measured() const { return measured_; }

private:
  PreparedClip(Clip clip, HumanoidMapping mapping, Segmentation segmentation);
  // `clip` is valid: checks the tiling, then measures.
  static Result<PreparedClip> fromValidClip(Clip clip, HumanoidMapping mapping,
                                            Segmentation segmentation);
  friend Result<PreparedClip> prepareClip(Clip clip, HumanoidMapping mapping,
                                          Segmentation segmentation);
  friend Result<PreparedClip> prepareClip(Clip clip, const MappingOverrides& overrides,
                                          const SegmentOptions& options);

  Clip clip_;
  HumanoidMapping mapping_;
  Segmentation segmentation_;
  ClipMeasurements measured_;
};

// Errors: a clip that fails Clip::validate() (where = the clip's name); a segmentation that
// does not tile the clip's frames (where = "segmentation...").
[[nodiscard]] Result<PreparedClip> prepareClip(Clip clip, HumanoidMapping mapping,
                                               Segmentation segmentation);

// The same after mapping the clip (mapHumanoid with `overrides`; its errors as they are, its
// warnings in mapping().warnings) and segmenting it (segmentClip with `options`).
[[nodiscard]] Result<PreparedClip> prepareClip(Clip clip, const MappingOverrides& overrides,
                                               const SegmentOptions& options);

} // namespace emotionize
