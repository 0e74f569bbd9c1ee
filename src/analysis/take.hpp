#pragma once
// One take prepared for analysis: the clip, its humanoid mapping, its segmentation and its
// measurements (emotion/measure.hpp). A pair of takes (neutral and emotional) must be
// segmented on the same main end effector, or their speeds would compare different limbs, so
// the caller passes the neutral take's effector when loading the emotional one.

#include <filesystem>
#include <optional>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "emotion/measure.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

struct Take {
  std::filesystem::path path; // empty for a clip made in memory (an emotionize output)
  Clip clip;
  HumanoidMapping mapping;
  Segmentation segmentation;
  ClipMeasurements measured;
  // The main end effector's body-space speed per period (path / duration) and its peak speed
  // (largest frame-to-frame speed), one entry per period, m/s.
  std::vector<double> period_mean_speed;
  std::vector<double> period_peak_speed;
};

// Reads the first clip of a BVH/glTF file, maps it automatically and segments it on
// `mainEffector` (automatic when empty). Errors name the file.
[[nodiscard]] Result<Take> loadTake(const std::filesystem::path& path,
                                    std::optional<Role> mainEffector);

// An emotionize output of `source` (same skeleton), measured on the source's periods carried
// through the time warp, so both takes are measured over the same stretches of motion.
[[nodiscard]] Take outputTake(const Take& source, Clip clip, const TimeWarp& warp);

} // namespace emotionize
