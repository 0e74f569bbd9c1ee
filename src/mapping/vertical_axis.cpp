#include "mapping/vertical_axis.hpp"

#include <cmath>

namespace emotionize {

glm::vec3 verticalAxis(const glm::vec3& characterUp) {
  int axis = 1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(characterUp[i]) > std::abs(characterUp[axis])) {
      axis = i;
    }
  }
  glm::vec3 vertical{0.0F};
  vertical[axis] = characterUp[axis] < 0.0F ? -1.0F : 1.0F;
  return vertical;
}

} // namespace emotionize
