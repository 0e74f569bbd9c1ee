#pragma once
// One take prepared for analysis: the clip, its humanoid mapping, its segmentation and its
// measurements (emotion/measure.hpp). A pair of takes (neutral and emotional) must be
// segmented on the same main end effector, or their speeds would compare different limbs, so
// the caller passes the neutral take's effector when loading the emotional one.

#include <filesystem>
#include <optional>
#include <vector>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "emotion/measure.hpp"
#include "emotion/prepared_clip.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// What the style comparison (analysis/style_change.hpp) reads of a take: its periods, its
// measurements over them, and the main end effector's body-space speed per period (path /
// duration) and peak speed (largest frame-to-frame speed), one entry per period, m/s.
struct TakeMeasures {
  Segmentation segmentation;
  ClipMeasurements measured;
  std::vector<double> period_mean_speed;
  std::vector<double> period_peak_speed;
};

// A take read from a file: prepared for the modifier chain (emotion/prepared_clip.hpp) and
// measured on its own periods.
struct Take {
  std::filesystem::path path;
  PreparedClip prepared;
  TakeMeasures measures;
};

// Reads the first clip of a BVH/glTF file, maps it automatically and segments it on
// `mainEffector` (automatic when empty). Errors name the file.
[[nodiscard]] Result<Take> loadTake(const std::filesystem::path& path,
                                    std::optional<Role> mainEffector);

// An emotionize output of `source` (same skeleton), measured on the source's periods carried
// through the time warp, so both takes are measured over the same stretches of motion.
[[nodiscard]] TakeMeasures measureOutput(const Take& source, const Clip& output,
                                         const TimeWarp& warp);

} // namespace emotionize
