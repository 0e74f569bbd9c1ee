#pragma once
// Effector targets from the character file (a hand at the moment it grabs, a foot on a step):
// at the output frame closest to the target's source time, the effector is put back at the
// source's model-space position (two-bone IK on its arm or leg chain, elbow or knee kept in
// its bending plane) and/or orientation; the hold fades in and out over `blend_frames` output
// frames on each side, following the time-warped source there.
//
// Times are on the source clip's time axis (Clip::timeOf: start_time_s + frame / fps).
// Effectors with a two-bone chain: leftHand, rightHand (upper arm, forearm, hand) and leftFoot,
// rightFoot (thigh, shin, foot). Targets on other roles, on unmapped chains or outside the
// clip are reported as skipped, with the reason.

#include <optional>
#include <string>
#include <vector>

#include "core/clip.hpp"
#include "mapping/character_file.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/stride.hpp"
#include "modify/time_warp.hpp"
#include "modify/warped_source.hpp"

namespace emotionize {

// How far the effector was from its goal at the held frame, before and after the hold.
struct HoldErrors {
  double position_before_cm = 0.0;
  double position_after_cm = 0.0;
  double orientation_before_deg = 0.0;
  double orientation_after_deg = 0.0;
};

struct HeldTarget {
  int output_frame = 0;
  double output_time_s = 0.0;
  HoldErrors errors;
};

// One target's outcome: held, or skipped with the reason.
struct TargetOutcome {
  Role effector = Role::rightHand;
  double source_time_s = 0.0;
  std::optional<std::string> skipped;
  std::optional<HeldTarget> held; // set exactly when `skipped` is not
};

// Changes `output` in place (it must be hemisphere-continuous, as a valid Clip is; only the
// held chains' tracks are re-aligned afterwards); `warp` has one source frame per output frame.
// With a stride (modify/stride.hpp) a target moves with the body: by the shift at its time.
// Returns one outcome per target, in order.
[[nodiscard]] std::vector<TargetOutcome>
holdEffectorTargets(Clip& output, const Clip& source, const TimeWarp& warp,
                    const WarpedSource& warped, const HumanoidMapping& mapping,
                    const std::vector<EffectorTarget>& targets, int blend_frames,
                    const StrideShift& stride = {});

} // namespace emotionize
