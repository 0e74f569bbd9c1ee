#pragma once
// Whether a clip loops: its first and last pose are the same, root travel aside. The one home of
// loop detection (the quality measurement and any modifier that keeps loops use it).
//
// The pose is compared through the model-space positions of the mapped joints (metres) with
// the hips' horizontal travel from the first to the last frame taken out, so a walk cycle with
// root motion counts as a loop; vertical travel and turning do not come out (a clip that
// climbs or turns does not loop). The seam is the largest distance of a mapped joint between
// the two poses.
//
// A clip loops when its seam is at most kLoopStepAllowance times its largest one-frame move at
// either end (frame 0 to 1, frame n-2 to n-1, measured the same way: a cycle whose last frame
// is the one before the first) plus kLoopTolerance times the body height (a cycle whose last
// frame repeats the first, within capture noise). A clip that starts and ends in the same
// still pose is a loop in this sense too: its variants must also end where they begin.

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

inline constexpr double kLoopStepAllowance = 1.5;
inline constexpr double kLoopTolerance = 0.01; // of body height

struct LoopSeam {
  double seam_m = 0.0;          // largest distance of a mapped joint between first and last pose
  Role worst_role = Role::hips; // the joint with that distance
  double end_step_m = 0.0;      // largest one-frame move of a mapped joint at either end
  double end_time_s = 0.0;      // the clip's last frame (clip.timeOf), where the seam is
  bool loops = false;
};

// Clips with fewer than 3 frames or no mapped hips never loop (seam 0).
[[nodiscard]] LoopSeam measureLoopSeam(const Clip& clip, const HumanoidMapping& mapping);

} // namespace emotionize
