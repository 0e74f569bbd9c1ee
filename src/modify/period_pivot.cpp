#include "modify/period_pivot.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numeric>

namespace emotionize {
namespace {

float smoothstep(double t) {
  const double c = std::clamp(t, 0.0, 1.0);
  return static_cast<float>(c * c * (3.0 - 2.0 * c));
}

// How far the cross-fade between periods of swings `a` and `b` moves from the boundary towards
// `b`, in half-widths: from 0 for equal swings to 1/2 when one side is still, so at most 3/4 of
// it lies in the period that swings more. Farther (wholly inside it) would pin that period's
// boundary frames to the neighbours' pivots, and its swing would then shrink only from the
// inside, moving the middle of its range (the posture measure) instead of its ends.
double fadeShift(double a, double b) {
  return a + b > 0.0 ? 0.5 * (b - a) / (a + b) : 0.0;
}

// Cross-fades from period `a` into `b` over half-width `half` frames around `centre` (a frame,
// possibly outside the clip for the loop seam).
void fade(std::vector<PivotBlend>& blend, int a, int b, double centre, double half) {
  if (half <= 0.0) {
    return;
  }
  const int frameCount = static_cast<int>(blend.size());
  const int first = std::max(0, static_cast<int>(std::ceil(centre - half)));
  const int last = std::min(frameCount - 1, static_cast<int>(std::floor(centre + half)));
  for (int k = first; k <= last; ++k) {
    if (std::abs(k - centre) < half) {
      blend[k] = {a, b, smoothstep((k - centre + half) / (2.0 * half))};
    }
  }
}

// Progress at every frame: the path so far plus kPivotTimeShare of the mean step per step
// (one per step when the track never moves).
std::vector<double> progress(std::span<const double> steps) {
  const double path = std::accumulate(steps.begin(), steps.end(), 0.0);
  const double time = steps.empty() || path <= 0.0
                          ? 1.0
                          : kPivotTimeShare * path / static_cast<double>(steps.size());
  std::vector<double> u(steps.size() + 1, 0.0);
  for (size_t k = 0; k < steps.size(); ++k) {
    u[k + 1] = u[k] + steps[k] + time;
  }
  return u;
}

// The blend from period a's mean into b's at progress `at`, between a's centre `from` and b's
// `to`, their boundary at `boundary`: a smoothstep of the share of the way, bent by a power so
// that it passes 1/2 at the boundary (as near as the bend's bound allows). Each period then meets
// its neighbours halfway between the means, as scaling each about its own mean would on average,
// and keeps the middle of its range (the posture measure) where its sides travel alike.
PivotBlend centreToCentre(int a, int b, double at, double from, double boundary, double to) {
  const double span = to - from;
  if (span <= 0.0) {
    return {a, b, 1.0F}; // single-instant periods leave no progress between their centres
  }
  const double share = std::clamp((at - from) / span, 0.0, 1.0);
  const double boundaryShare = std::clamp((boundary - from) / span, 0.01, 0.99);
  // The bend stays within [1/2, 2], so the weight's slope stays finite at both centres.
  const double bend = std::clamp(std::log(0.5) / std::log(boundaryShare), 0.5, 2.0);
  return {a, b, smoothstep(std::pow(share, bend))};
}

} // namespace

std::vector<PivotBlend> pathPivotBlend(const std::vector<Period>& periods,
                                       std::span<const double> steps, bool loop) {
  const int frameCount = static_cast<int>(steps.size()) + 1;
  std::vector<PivotBlend> blend(static_cast<size_t>(frameCount));
  const int count = static_cast<int>(periods.size());
  if (count == 0) {
    return blend;
  }
  const std::vector<double> u = progress(steps);
  std::vector<double> centre;
  for (const Period& p : periods) {
    centre.push_back(0.5 * (u[p.start_frame] + u[p.end_frame]));
  }
  // Across a loop's seam the last frame is the first again: the progress from the last centre
  // to the end continues from the start to the first centre.
  const double end = u.back();
  int p = 0; // the last centre at or before the frame's progress
  for (int k = 0; k < frameCount; ++k) {
    while (p + 1 < count && centre[p + 1] <= u[k]) {
      ++p;
    }
    const bool wraps = loop && count > 1;
    if (u[k] < centre.front()) {
      blend[k] =
          wraps ? centreToCentre(count - 1, 0, u[k] + end, centre.back(), end, centre.front() + end)
                : PivotBlend{0, 0, 0.0F};
    } else if (p + 1 < count) {
      blend[k] = centreToCentre(p, p + 1, u[k], centre[p], u[periods[p].end_frame], centre[p + 1]);
    } else {
      blend[k] = wraps
                     ? centreToCentre(count - 1, 0, u[k], centre.back(), end, centre.front() + end)
                     : PivotBlend{p, p, 0.0F};
    }
  }
  return blend;
}

std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods, int frameCount,
                                         bool loop, const std::vector<double>& swing,
                                         double fade_share) {
  std::vector<PivotBlend> blend(static_cast<size_t>(std::max(frameCount, 0)));
  const int count = static_cast<int>(periods.size());
  for (int i = 0; i < count; ++i) {
    const int end = std::min(periods[i].end_frame, frameCount - 1);
    for (int k = std::max(periods[i].start_frame, 0); k <= end; ++k) {
      blend[k] = {i, i, 0.0F};
    }
  }
  const auto length = [&](int i) {
    return static_cast<double>(periods[i].end_frame - periods[i].start_frame);
  };
  // The fade from period a into b around each of `boundaries`.
  const auto between = [&](int a, int b, std::initializer_list<double> boundaries) {
    // Each period's part of the fade, (1 -+ s) half-widths, stays within fade_share of it.
    const double s = fadeShift(swing[a], swing[b]);
    const double half = fade_share * std::min(length(a) / (1.0 - s), length(b) / (1.0 + s));
    const double shift = half * s;
    for (const double boundary : boundaries) {
      fade(blend, a, b, boundary + shift, half);
    }
  };
  for (int i = 0; i + 1 < count; ++i) {
    between(i, i + 1, {static_cast<double>(periods[i].end_frame)});
  }
  if (loop && count > 1) {
    between(count - 1, 0, {0.0, static_cast<double>(frameCount - 1)});
  }
  return blend;
}

} // namespace emotionize
