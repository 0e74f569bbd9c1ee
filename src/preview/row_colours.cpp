#include "preview/row_colours.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace emotionize {

Rgb rowColour(const std::string& name, int index) {
  if (index == 0) {
    return {0.27, 0.27, 0.27};
  }
  if (name == "neutral") {
    return {0.55, 0.55, 0.55};
  }
  if (name == "sad") {
    return {0.18, 0.44, 0.82};
  }
  if (name == "angry") {
    return {0.82, 0.16, 0.16};
  }
  if (name == "happy") {
    return {0.90, 0.58, 0.0};
  }
  static constexpr std::array<Rgb, 4> kOthers = {
      {{0.48, 0.25, 0.71}, {0.10, 0.62, 0.47}, {0.65, 0.46, 0.11}, {0.91, 0.16, 0.54}}};
  return kOthers[static_cast<size_t>(index) % kOthers.size()];
}

std::string cssColour(const Rgb& colour) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(v * 255.0)); };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(colour.r), byte(colour.g), byte(colour.b));
  return text;
}

} // namespace emotionize
