#pragma once
// The vertical of a character: the world axis nearest to its up.

#include <glm/glm.hpp>

namespace emotionize {

// The world axis (+-X, +-Y, +-Z) nearest to the character's up: the vertical for floors,
// heights and horizontal drift. The character frame's up leans with the first frame's posture
// (a walker leaning 5 degrees forward would otherwise see the floor rise along its path).
[[nodiscard]] glm::vec3 verticalAxis(const glm::vec3& characterUp);

} // namespace emotionize
