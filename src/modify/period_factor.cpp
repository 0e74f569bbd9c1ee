#include "modify/period_factor.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {
namespace {

constexpr double kTolerance = 5e-3; // relative to the target
constexpr int kSweeps = 3;
constexpr int kSecantSteps = 8;

double blended(const PivotBlend& b, const std::vector<double>& periodFactor) {
  const double a = periodFactor[b.period_a];
  return a + static_cast<double>(b.weight) * (periodFactor[b.period_b] - a);
}

// The frames whose factor depends on each period's.
std::vector<std::vector<int>> framesOfPeriods(const std::vector<PivotBlend>& blend,
                                              int periodCount) {
  std::vector<std::vector<int>> frames(static_cast<size_t>(periodCount));
  for (int k = 0; k < static_cast<int>(blend.size()); ++k) {
    frames[blend[k].period_a].push_back(k);
    if (blend[k].period_b != blend[k].period_a) {
      frames[blend[k].period_b].push_back(k);
    }
  }
  return frames;
}

} // namespace

std::vector<double> frameFactors(const std::vector<PivotBlend>& blend,
                                 const std::vector<double>& periodFactor) {
  std::vector<double> out(blend.size());
  for (size_t k = 0; k < blend.size(); ++k) {
    out[k] = blended(blend[k], periodFactor);
  }
  return out;
}

std::vector<double> solvePeriodFactors(const std::vector<PivotBlend>& blend, int periodCount,
                                       double factor, const std::vector<double>& target,
                                       const PeriodMeasure& measure) {
  std::vector<double> g(static_cast<size_t>(periodCount), factor);
  std::vector<double> perFrame = frameFactors(blend, g);
  const std::vector<std::vector<int>> frames = framesOfPeriods(blend, periodCount);
  const double high = 2.0 * std::max(factor, 0.0);
  const auto set = [&](int p, double value) {
    g[p] = value;
    for (const int k : frames[p]) {
      perFrame[k] = blended(blend[k], g);
    }
  };
  bool changed = true;
  for (int sweep = 0; sweep < kSweeps && changed; ++sweep) {
    changed = false;
    for (int p = 0; p < periodCount; ++p) {
      const double goal = target[p];
      const double tolerance = kTolerance * std::abs(goal);
      const double start = g[p];
      double g0 = start;
      double a0 = measure(p, perFrame);
      double bestG = g0;
      double bestError = std::abs(a0 - goal);
      double g1 = a0 > 0.0 ? std::clamp(g0 * goal / a0, 0.0, high) : g0;
      for (int step = 0; step < kSecantSteps && bestError > tolerance && g1 != g0; ++step) {
        set(p, g1);
        const double a1 = measure(p, perFrame);
        if (std::abs(a1 - goal) < bestError) {
          bestG = g1;
          bestError = std::abs(a1 - goal);
        }
        if (a1 == a0) {
          break;
        }
        const double next = std::clamp(g1 - (a1 - goal) * (g1 - g0) / (a1 - a0), 0.0, high);
        g0 = g1;
        a0 = a1;
        g1 = next;
      }
      changed = changed || bestG != start;
      set(p, bestG);
    }
  }
  return g;
}

} // namespace emotionize
