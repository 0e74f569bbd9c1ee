#pragma once
// Whether a clip loops: its first and last pose are the same, root travel aside. The one home of
// loop detection (the quality measurement and any modifier that keeps loops use it).
//
// Poses are compared through the model-space positions of the mapped joints (metres), each
// frame's taken relative to that frame's hips projected on the floor (the hips' horizontal
// position), so a walk cycle with root motion counts as a loop; vertical travel and turning stay
// in (a clip that climbs or turns does not loop). Two ways to close a cycle are accepted:
// - closed: the last frame repeats the first; the seam is the largest distance of a mapped
//   joint between the first and the last pose;
// - open: the last frame is the one before the first; the seam is the largest distance of a
//   mapped joint between the first pose and the pose one frame after the last, extrapolated
//   from the last two frames (2 last - second-to-last).
// The clip's seam is the smaller of the two; it loops when that is at most kLoopTolerance times
// the body height. A clip that starts and ends in the same still pose is a (closed) loop too:
// its variants must also end where they begin.

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

inline constexpr double kLoopTolerance = 0.01; // of body height

struct LoopSeam {
  double seam_m = 0.0;          // the smaller of the closed and the open seam
  Role worst_role = Role::hips; // the joint farthest off in that seam
  bool open = false;            // the open seam is the smaller
  double end_time_s = 0.0;      // the clip's last frame (clip.timeOf), where the seam is
  bool loops = false;
};

// Clips with fewer than 3 frames or no mapped hips never loop (seam 0).
[[nodiscard]] LoopSeam measureLoopSeam(const Clip& clip, const HumanoidMapping& mapping);

} // namespace emotionize
