#include "io/key_rate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace emotionize {
namespace {

constexpr double kMaxFps = 120.0;
constexpr double kSnapRelative = 1e-3; // 1/interval this close to an integer is that integer
constexpr double kSingleKeyFps = 30.0; // nothing to learn a rate from

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

bool keysOnGrid(const std::vector<SamplerTrack>& tracks, double start, double fps) {
  for (const SamplerTrack& track : tracks) {
    for (const float key : track.times) {
      const double frames = (key - start) * fps;
      if (std::abs(frames - std::round(frames)) / fps > kKeyOnGridSeconds) {
        return false;
      }
    }
  }
  return true;
}

} // namespace

KeyRate chooseKeyRate(const std::vector<SamplerTrack>& tracks, double start,
                      const std::string& label) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const SamplerTrack& track : tracks) {
    for (std::size_t k = 1; k < track.times.size(); ++k) {
      smallest = std::min(smallest, static_cast<double>(track.times[k]) - track.times[k - 1]);
    }
  }
  if (!std::isfinite(smallest)) {
    return {kSingleKeyFps, label + ": no two keys to learn a rate from; sampled at " +
                               number(kSingleKeyFps) + " fps"};
  }
  double fps = 1.0 / smallest;
  const double snapped = std::round(fps);
  if (std::abs(fps - snapped) <= kSnapRelative * fps) {
    fps = snapped;
  }
  if (fps > kMaxFps) {
    fps = kMaxFps;
  } else if (fps < 1.0) {
    fps *= std::ceil(1.0 / fps); // an integer multiple keeps every key on the grid
  }
  bool onGrid = keysOnGrid(tracks, start, fps);
  // Keys at a rate that is not an integer (a BVH's "Frame Time: 0.03333" is 30.003 fps) are
  // on their own grid, not the snapped one; the mean interval of the longest track measures
  // that rate exactly, where one float interval is off by the keys' rounding.
  if (!onGrid) {
    const SamplerTrack& longest =
        *std::max_element(tracks.begin(), tracks.end(), [](const auto& a, const auto& b) {
          return a.times.size() < b.times.size();
        });
    const double mean = (static_cast<double>(longest.times.back()) - longest.times.front()) /
                        static_cast<double>(longest.times.size() - 1);
    if (mean > 0.0 && 1.0 / mean <= kMaxFps && keysOnGrid(tracks, start, 1.0 / mean)) {
      fps = 1.0 / mean;
      onGrid = true;
    }
  }
  // Keys off the grid (Fox's Run has a 1/120 s shift half-way) may sit on a finer one.
  for (double multiple = 2.0; !onGrid && fps * multiple <= kMaxFps; ++multiple) {
    if (keysOnGrid(tracks, start, fps * multiple)) {
      fps *= multiple;
      onGrid = true;
    }
  }
  const std::string spacing = "smallest key interval " + number(smallest) + " s";
  return {fps, onGrid ? label + ": " + spacing + "; sampled at " + number(fps) +
                            " fps, every key kept exactly"
                      : label + ": " + spacing +
                            ", not every key falls on a sampling grid; resampled at " +
                            number(fps) + " fps"};
}

double samplesToReach(double start, double end, double fps) {
  return std::ceil(std::max(0.0, (end - start) * fps - kKeyOnGridSeconds * fps)) + 1.0;
}

} // namespace emotionize
