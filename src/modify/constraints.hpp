#pragma once
// The constraint pass, run on each emotional variant after the modifier chain (and its speed
// time warp): keeps the source's planted feet planted (modify/foot_lock.hpp) and holds the
// character file's effector targets (modify/effector_targets.hpp), so changing ranges and
// posture no longer makes feet slide or grabs miss.
//
// Inputs: `output` is the modified clip (same skeleton as `source`, output frames, a valid Clip:
// hemisphere-continuous); `warp`
// maps each output frame to the source frame it shows (an empty warp, or one whose length
// differs from the output, is taken as the identity when output and source have the same frame
// count). Contacts and target times are in the source's frames and time.
//
// Only leg joints (thigh, shin, foot, toe rotations), the hips joint's local translation (when a
// planted leg cannot reach) and the arm chains of effector targets on hands change: the spine,
// neck, head and arms keep their local transforms otherwise.
//
// The report (JSON):
//   enabled, blend_frames, effector_targets [modify/effector_targets.hpp],
//   contact_count (contacts held), mean_drift_cm {source, before, after} over them,
//   hips_path_m {source, output} (horizontal path length: the same ground, covered in the
//   output's time),
//   contacts [{side, source_frames [first, last], output_frames [first, last],
//              drift_cm {source, before, after}, max_target_error_mm, max_correction_deg,
//              pelvis_lowered_cm}] or, for a contact not held, {side, source_frames, not_held}.
// drift_cm is the horizontal foot drift (modify/foot_drift.hpp) over the contact's output
// frames: of the time-warped source, of the output before and after the pass.
// max_target_error_mm is the largest distance of the foot from where the time-warped source has
// it; max_correction_deg the largest change of a thigh or shin rotation, blend frames included.
// A pass that cannot run says why under "skipped" and leaves `output` as is. An `output` that
// is the source itself, frame for frame (the neutral profile), keeps its feet as they are:
// they already are where the source has them.

#include <vector>

#include <nlohmann/json.hpp>

#include "core/clip.hpp"
#include "mapping/character_file.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

struct ConstraintResult {
  nlohmann::ordered_json report;
};

// Blend time on each side of a hold; "a few frames" at any frame rate (3 at 30 fps).
inline constexpr double kConstraintBlendSeconds = 0.1;

ConstraintResult applyConstraints(Clip& output, const Clip& source, const TimeWarp& warp,
                                  const HumanoidMapping& mapping, const Segmentation& segmentation,
                                  const std::vector<EffectorTarget>& targets);

} // namespace emotionize
