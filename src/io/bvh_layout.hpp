#pragma once
// How a BVH input laid out its data, kept so that a BVH output of it can reproduce the file's
// hierarchy, channel layout and units (io/bvh_writer.hpp). Filled by the BVH reader; nothing
// between the readers and the writers looks inside it.
//
// Validity: one entry per clip joint in channels and end_site (the clip's joint order, which is
// the file's declaration order); End Sites have no channels. scale_to_metres > 0 is the factor
// the reader applied (file units -> metres).

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace emotionize {

enum class BvhChannel : std::uint8_t {
  xPosition,
  yPosition,
  zPosition,
  xRotation,
  yRotation,
  zRotation
};

// The channel keywords, in BvhChannel order.
inline constexpr std::array<std::string_view, 6> kBvhChannelNames = {
    "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};

struct BvhLayout {
  double scale_to_metres = 1.0;
  std::vector<std::vector<BvhChannel>> channels; // per joint, in the file's order
  std::vector<bool> end_site;                    // per joint: written as "End Site"
  // Per joint, for each rotation channel in channel order (degrees): its value in the first
  // frame and the least and greatest value over all frames. A rotation has many Euler spellings
  // (angles +-360, the twin solution); the writer starts from the one the file used and keeps
  // each channel in the file's range (a file wrapping at +-180 stays wrapped, one that unwinds
  // a pirouette to 570 stays unwound).
  struct AngleTrack {
    double first = 0.0;
    double low = 0.0;
    double high = 0.0;
  };
  std::vector<std::vector<AngleTrack>> angles_deg;
};

} // namespace emotionize
