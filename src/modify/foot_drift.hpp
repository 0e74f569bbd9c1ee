#pragma once
// How far a planted joint slides: the largest horizontal distance (perpendicular to `up`) of
// its model-space position from where it was at the first frame of the interval. Metres.
// Used for the constraint report and its tests, on source and output clips alike.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/clip.hpp"
#include "mapping/vertical_axis.hpp" // verticalAxis, which callers of horizontalDrift need

namespace emotionize {

// positions: one per frame of the interval, model space. up: unit vector.
[[nodiscard]] float horizontalDrift(std::span<const glm::vec3> positions, const glm::vec3& up);

// Model-space positions of `joint` over frames first..last (inclusive) of a clip.
[[nodiscard]] std::vector<glm::vec3> jointTrack(const Clip& clip, int joint, int first, int last);

} // namespace emotionize
