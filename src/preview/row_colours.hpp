#pragma once
// Colours of the preview's rows and marks, shared by the picture and the player page, so the
// two read alike: the source is dark grey, the shipped emotions have their own colours
// (sad blue, angry red, happy orange, neutral light grey), other profiles take the next colour
// of a fixed list.

#include <string>

namespace emotionize {

struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

// `index` is the row's position (0 = the source), for names without a colour of their own.
[[nodiscard]] Rgb rowColour(const std::string& name, int index);
[[nodiscard]] std::string cssColour(const Rgb& colour); // "#2f6fd0"

inline constexpr Rgb kLeftColour{0.10, 0.50, 0.55};  // left limbs and left foot contacts
inline constexpr Rgb kRightColour{0.72, 0.33, 0.17}; // right limbs and right foot contacts
inline constexpr Rgb kCentreColour{0.20, 0.20, 0.20};
inline constexpr Rgb kOutgoingColour{0.80, 0.88, 0.96};
inline constexpr Rgb kIncomingColour{0.96, 0.86, 0.80};
inline constexpr Rgb kHoldColour{0.86, 0.86, 0.86};

} // namespace emotionize
