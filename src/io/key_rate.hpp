#pragma once
// The sampling rate for keyed animation tracks that carry no frame rate of their own (glTF,
// Collada), and the number of uniform samples that reach their last key.
//
// Rate, per animation: 1 / the smallest interval between consecutive keys over all its tracks,
// snapped to the nearest integer when within 1e-3 relative; capped at 120 fps; below 1 fps
// multiplied by the smallest integer that reaches 1 fps (so the keys stay on the grid). A key
// counts as on the grid when it lies within kKeyOnGridSeconds of a sample time. When some key is
// off that grid: first the rate from the mean key interval of the longest track (uniform keys at
// a non-integer rate, such as a BVH's "Frame Time: 0.03333", 30.003 fps), then the smallest
// integer multiple of the rate up to 120 fps that puts every key on its grid. No two keys at
// all: 30 fps.

#include <string>
#include <vector>

#include "io/gltf_sampler.hpp"

namespace emotionize {

inline constexpr double kKeyOnGridSeconds = 1e-4;

struct KeyRate {
  double fps = 30.0;
  std::string note; // "<label>: smallest key interval ... s; sampled at ... fps, ..."
};

// `tracks` must be non-empty with increasing key times; `start` is the earliest key.
[[nodiscard]] KeyRate chooseKeyRate(const std::vector<SamplerTrack>& tracks, double start,
                                    const std::string& label);

// Uniform samples from `start` at `fps` needed to reach `end` (a key within kKeyOnGridSeconds
// of a sample counts as reached); a double, so callers can check it against their limits before
// converting.
[[nodiscard]] double samplesToReach(double start, double end, double fps);

} // namespace emotionize
