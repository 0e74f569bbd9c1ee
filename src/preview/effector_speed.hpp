#pragma once
// The speed the filmstrip plots: the main end effector's speed relative to the body, the signal
// the periods are cut from (segment/period_finder.hpp effectorMotion: body space, smoothed over
// 1/15 s), in m/s, one value per frame of the clip.

#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

// All zero when `joint` is -1 (no main effector).
[[nodiscard]] std::vector<float> effectorSpeed(const Clip& clip, const HumanoidMapping& mapping,
                                               int joint);

} // namespace emotionize
