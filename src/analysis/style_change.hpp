#pragma once
// The change in movement style from a neutral take to an emotional one (or to an emotionize
// output), in the quantities an emotion profile controls. Takes of the same action differ in
// length (a sad walk may cover the same ground in twice the time), so tempo is a speed ratio,
// not a duration ratio.
//
// - tempo: ratio of the main end effector's mean body-relative speed (emotion/measure.hpp);
// - outgoing_vs_incoming: how much more the speed of outgoing periods changed than that of
//   incoming ones (the ratio of their speed ratios; above 1 movements away from the body
//   sped up more, as in anger); 1 when either take lacks either category;
// - peakiness: ratio of the median over moving periods of (peak speed / mean speed); above 1
//   the emotional take has sharper velocity peaks;
// - range A/B/C and bounce: ratio of the rotation (height) amplitudes about the period means;
// - head and spine pitch: difference in degrees, positive = bent further forward.
// Ratios whose neutral value is (near) zero are 1: there is nothing to scale.

#include <array>
#include <string>
#include <vector>

#include "analysis/take.hpp"

namespace emotionize {

struct StyleChange {
  double tempo = 1.0;
  double outgoing_vs_incoming = 1.0;
  double peakiness = 1.0;
  std::array<double, 3> range{1.0, 1.0, 1.0}; // by RangeCategory
  double bounce = 1.0;
  double head_pitch_deg = 0.0;
  double spine_pitch_deg = 0.0;
};

[[nodiscard]] StyleChange measureStyleChange(const TakeMeasures& neutral,
                                             const TakeMeasures& emotional);

// One row per quantity, for tables and for comparing changes: the name, and whether the
// quantity is a ratio (compared in log space) or an angle (compared as a difference).
struct StyleQuantity {
  std::string name;
  bool is_ratio;
  double (*get)(const StyleChange&);
};
[[nodiscard]] const std::vector<StyleQuantity>& styleQuantities();

} // namespace emotionize
