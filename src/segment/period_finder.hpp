#pragma once
// Period boundaries of one end effector's body-space trajectory, and the periods between them.
//
// A boundary is where the effector changes direction:
// - the ends of a hold (a stretch of at least `min_hold_frames` where the smoothed speed stays
//   below `hold_speed_mps`);
// - reversals along the local principal motion direction (of the positions within
//   +-`direction_window_frames`), with hysteresis: the motion must come back by
//   `reversal_amplitude_m` from an extreme before the extreme counts (mocap jitter never does);
// - pronounced speed minima (below 40% of the speed peaks within +-`direction_window_frames`
//   on both sides), which catch direction changes off the principal direction.
// No two boundaries (nor a boundary and the clip's ends) are closer than `min_period_frames`.
// Every threshold is relative to body height and fps (periodThresholds).
//
// Categories: hold when the mean speed over the period is below `hold_speed_mps`; otherwise
// outgoing when the distance from the body centre grows from the period's start to its end,
// incoming when it shrinks.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "segment/segmentation.hpp"

namespace emotionize {

struct PeriodThresholds {
  double smoothing_sigma_frames = 2.0; // Gaussian smoothing of trajectories
  float hold_speed_mps = 0.14F;
  float reversal_amplitude_m = 0.05F;
  int min_period_frames = 5;
  int min_hold_frames = 9;
  int direction_window_frames = 15;
};

// Thresholds for a character `height_m` tall sampled at `fps`.
[[nodiscard]] PeriodThresholds periodThresholds(float height_m, double fps);

// The smoothed body-space trajectory of the main end effector and of the body centre (both
// one sample per frame, equal lengths), and the effector's speed.
struct EffectorMotion {
  std::vector<glm::vec3> position; // metres, body space, smoothed
  std::vector<glm::vec3> centre;   // metres, body space, smoothed
  std::vector<glm::vec3> velocity; // metres per second, body space
  std::vector<float> speed;        // |velocity|
};

[[nodiscard]] EffectorMotion effectorMotion(std::span<const glm::vec3> position,
                                            std::span<const glm::vec3> centre, double fps,
                                            const PeriodThresholds& thresholds);

// Interior boundary frames (sorted, strictly inside (0, frameCount - 1)).
[[nodiscard]] std::vector<int> findBoundaries(const EffectorMotion& motion,
                                              const PeriodThresholds& thresholds);

// Periods tiling the clip at `boundaries` (interior frames, sorted, unique), with category,
// peak speed and path length. An empty motion gives one period [0, 0].
[[nodiscard]] std::vector<Period> periodsFromBoundaries(const std::vector<int>& boundaries,
                                                        const EffectorMotion& motion,
                                                        const PeriodThresholds& thresholds);

} // namespace emotionize
