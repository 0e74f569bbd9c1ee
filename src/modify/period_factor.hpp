#pragma once
// The per-period factors the range modifier scales by, so that each period measures what was
// asked although the pivot travels between the periods' means (modify/period_pivot.hpp).
//
// Why: the output is pivot(k) + g(k) · (input(k) - pivot(k)), so where the pivot slides
// towards a neighbour's mean it adds (1 - g) times its own travel to the motion, and the
// measure (emotion/amplitude.hpp) counts that travel as swing. When neighbouring means differ by
// more than a period's own swing (one-directional gesture periods, short periods) it is a large
// part of the period's amplitude. Solving each period's g for the measured amplitude takes it out.
//
// Frame k's factor blends the factors of its pivot's periods with the pivot's own weight, so
// the output stays as continuous as the pivot.

#include <functional>
#include <vector>

#include "modify/period_pivot.hpp"

namespace emotionize {

// The amplitude of period `period` of the output scaled by the per-frame factors.
using PeriodMeasure = std::function<double(int period, const std::vector<double>& frameFactor)>;

// Per frame: the blend of `periodFactor` with `blend`'s periods and weight.
[[nodiscard]] std::vector<double> frameFactors(const std::vector<PivotBlend>& blend,
                                               const std::vector<double>& periodFactor);

// Per-period factors in [0, 2 · factor], starting from `factor`, such that measure(p) meets
// target[p] (within 0.5%, or as near as the range allows): up to 3 Gauss-Seidel sweeps of a
// secant search per period, since a period's factor also reaches its neighbours' fades; they
// stop once a sweep changes nothing.
// A period whose target measure already holds at `factor` keeps it exactly.
[[nodiscard]] std::vector<double> solvePeriodFactors(const std::vector<PivotBlend>& blend,
                                                     int periodCount, double factor,
                                                     const std::vector<double>& target,
                                                     const PeriodMeasure& measure);

} // namespace emotionize
