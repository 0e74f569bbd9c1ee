#include "analysis/style_change.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {
namespace {

constexpr double kTiny = 1e-9;

double ratioOrOne(double before, double after) {
  return std::abs(before) > kTiny && std::abs(after) > kTiny ? after / before : 1.0;
}

// Mean speed over the periods of one category (total path / total time), 0 when none.
double categorySpeed(const TakeMeasures& take, PeriodCategory category) {
  double path = 0.0;
  int frames = 0;
  for (size_t i = 0; i < take.segmentation.periods.size(); ++i) {
    const Period& p = take.segmentation.periods[i];
    if (p.category == category) {
      const int length = p.end_frame - p.start_frame;
      path += take.period_mean_speed[i] * length;
      frames += length;
    }
  }
  return frames > 0 ? path / frames : 0.0;
}

// Median over periods that move of peak speed / mean speed.
double peakiness(const TakeMeasures& take) {
  std::vector<double> values;
  for (size_t i = 0; i < take.segmentation.periods.size(); ++i) {
    const Period& p = take.segmentation.periods[i];
    if (p.category != PeriodCategory::hold && p.end_frame - p.start_frame >= 2 &&
        take.period_mean_speed[i] > 0.0) {
      values.push_back(take.period_peak_speed[i] / take.period_mean_speed[i]);
    }
  }
  if (values.empty()) {
    return 0.0;
  }
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

} // namespace

StyleChange measureStyleChange(const TakeMeasures& neutral, const TakeMeasures& emotional) {
  const ClipMeasurements& n = neutral.measured;
  const ClipMeasurements& e = emotional.measured;
  StyleChange change;
  change.tempo = ratioOrOne(n.effector_speed_mps, e.effector_speed_mps);
  const auto categoryRatio = [&](PeriodCategory category) {
    return ratioOrOne(categorySpeed(neutral, category), categorySpeed(emotional, category));
  };
  change.outgoing_vs_incoming =
      categoryRatio(PeriodCategory::outgoing) / categoryRatio(PeriodCategory::incoming);
  change.peakiness = ratioOrOne(peakiness(neutral), peakiness(emotional));
  for (size_t c = 0; c < 3; ++c) {
    change.range[c] = ratioOrOne(n.range_amplitude_deg[c], e.range_amplitude_deg[c]);
  }
  change.bounce = ratioOrOne(n.bounce_amplitude_m, e.bounce_amplitude_m);
  change.head_pitch_deg = e.head_pitch_deg - n.head_pitch_deg;
  change.spine_pitch_deg = e.spine_pitch_deg - n.spine_pitch_deg;
  return change;
}

const std::vector<StyleQuantity>& styleQuantities() {
  static const std::vector<StyleQuantity> quantities = {
      {"tempo", true, [](const StyleChange& c) { return c.tempo; }},
      {"outgoing_vs_incoming", true, [](const StyleChange& c) { return c.outgoing_vs_incoming; }},
      {"peakiness", true, [](const StyleChange& c) { return c.peakiness; }},
      {"range_A", true, [](const StyleChange& c) { return c.range[0]; }},
      {"range_B", true, [](const StyleChange& c) { return c.range[1]; }},
      {"range_C", true, [](const StyleChange& c) { return c.range[2]; }},
      {"bounce", true, [](const StyleChange& c) { return c.bounce; }},
      {"head_pitch_deg", false, [](const StyleChange& c) { return c.head_pitch_deg; }},
      {"spine_pitch_deg", false, [](const StyleChange& c) { return c.spine_pitch_deg; }},
  };
  return quantities;
}

} // namespace emotionize
