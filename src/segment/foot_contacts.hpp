#pragma once
// Foot contacts: the intervals in which a foot is planted on the floor, in model space (root
// motion included, so a foot that slides with the body while the character walks is not
// planted).
//
// A joint (foot, and toes where mapped) is planted while it is near the floor and its
// horizontal speed is near zero, with hysteresis: it plants when its height above the floor is
// below `plant_height_m` and its speed below `plant_speed_mps`, and lifts when either exceeds
// the lift threshold. The floor is, per joint kind (foot or toes), the lower of the two sides'
// 5th-percentile heights along the clip's +Y (not the character's up, which leans with the
// posture). A side is planted while its foot or toes is; intervals shorter than
// `min_contact_frames` are dropped. Thresholds are relative to body height and fps
// (contactThresholds).

#include <vector>

#include "mapping/humanoid_mapping.hpp"
#include "segment/effector_signals.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

struct ContactThresholds {
  double smoothing_sigma_frames = 1.0;
  float plant_height_m = 0.05F;
  float lift_height_m = 0.085F;
  float plant_speed_mps = 0.26F;
  float lift_speed_mps = 0.43F;
  int min_contact_frames = 3;
};

[[nodiscard]] ContactThresholds contactThresholds(float height_m, double fps);

// Contacts of both feet, sorted by start frame (left before right on ties).
// The joints findFootContacts reads: the feet and the toes.
[[nodiscard]] std::vector<int> footContactJoints(const HumanoidMapping& mapping);

[[nodiscard]] std::vector<FootContact> findFootContacts(const ModelTracks& tracks,
                                                        const HumanoidMapping& mapping, double fps,
                                                        const ContactThresholds& thresholds);

} // namespace emotionize
