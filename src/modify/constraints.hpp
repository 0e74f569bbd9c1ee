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
// What the pass did (ConstraintResult, written into the report by pipeline/report_json.hpp):
// the contacts it held and, per contact, the horizontal foot drift (modify/foot_drift.hpp) over
// the contact's output frames: of the time-warped source, of the output before and after the
// pass; the largest distance of the foot from where the time-warped source has it; the largest
// change of a thigh or shin rotation, blend frames included; how far the pelvis was lowered.
// The hips' horizontal path length compares the ground covered (the same ground, in the
// output's time). A pass that cannot run says why (`skipped`) and leaves `output` as is. An
// `output` that is the source itself, frame for frame (the neutral profile), keeps its feet as
// they are: they already are where the source has them.

#include <optional>
#include <string>
#include <vector>

#include "core/clip.hpp"
#include "mapping/character_file.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/effector_targets.hpp"
#include "modify/stride.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// Horizontal foot drift, centimetres: of the time-warped source, of the output before and
// after the pass.
struct DriftCm {
  double source = 0.0;
  double before = 0.0;
  double after = 0.0;
};

struct HeldContact {
  int output_first = 0; // output frames the contact was held over
  int output_last = 0;
  DriftCm drift;
  double max_target_error_mm = 0.0;
  double max_correction_deg = 0.0;
  double pelvis_lowered_cm = 0.0;
};

// One foot contact of the source: held, or not held with the reason.
struct ContactOutcome {
  Side side = Side::left;
  int source_first = 0; // source frames of the contact
  int source_last = 0;
  std::optional<std::string> not_held;
  std::optional<HeldContact> held; // set exactly when `not_held` is not
};

struct HipsPathM {
  double source = 0.0;
  double output = 0.0;
};

struct ConstraintResult {
  std::optional<std::string> skipped; // why the pass did not run; nothing below is set then
  int blend_frames = 0;
  std::vector<TargetOutcome> effector_targets;
  int contact_count = 0;              // contacts held
  DriftCm mean_drift;                 // over the held contacts
  std::optional<HipsPathM> hips_path; // unset without a mapped hips joint
  std::vector<ContactOutcome> contacts;
};

// Blend time on each side of a hold; "a few frames" at any frame rate (3 at 30 fps).
inline constexpr double kConstraintBlendSeconds = 0.1;

// Changes `output` in place; the result says what it did (a caller after the held clip alone
// may ignore it).
// `stride` (modify/stride.hpp, from the chain) moves each footprint by its contact's shift and
// each effector target by the shift at its time: the feet are planted there, and the target
// errors are measured from there.
ConstraintResult applyConstraints(Clip& output, const Clip& source, const TimeWarp& warp,
                                  const HumanoidMapping& mapping, const Segmentation& segmentation,
                                  const std::vector<EffectorTarget>& targets,
                                  const StrideShift& stride = {});

} // namespace emotionize
