#include "analysis/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "emotion/profile_schema.hpp"
#include "modify/chain.hpp"

namespace emotionize {
namespace {

enum class Update { ratio, angle, sharpness };

struct FittedParameter {
  const char* path;
  const char* quantity; // a name from styleQuantities()
  Update update;
};

constexpr FittedParameter kFitted[] = {
    {"/speed/tempo_factor", "tempo", Update::ratio},
    {"/speed/outgoing_factor", "outgoing_vs_incoming", Update::ratio},
    {"/speed/acceleration_sharpness", "peakiness", Update::sharpness},
    {"/range/scale_A", "range_A", Update::ratio},
    {"/range/scale_B", "range_B", Update::ratio},
    {"/range/scale_C", "range_C", Update::ratio},
    {"/range/bounce_scale", "bounce", Update::ratio},
    {"/posture/spine/pitch_deg", "spine_pitch_deg", Update::angle},
    {"/posture/head/pitch_deg", "head_pitch_deg", Update::angle},
};

// How strongly sharpness reacts to a peakiness error: sharpness 1 roughly doubles the peak to
// mean speed ratio of a period, so one unit of log-ratio error moves it by about 1.5.
constexpr double kSharpnessGain = 1.5;

const ProfileKey& schemaKey(const std::string& path) {
  const auto& schema = profileSchema();
  return *std::find_if(schema.begin(), schema.end(),
                       [&](const ProfileKey& key) { return key.path == path; });
}

double quantity(const StyleChange& change, const std::string& name) {
  for (const StyleQuantity& q : styleQuantities()) {
    if (q.name == name) {
      return q.get(change);
    }
  }
  return 0.0;
}

bool withinTolerance(const StyleChange& target, const StyleChange& achieved,
                     const CalibrationOptions& options) {
  for (const FittedParameter& p : kFitted) {
    const double t = quantity(target, p.quantity);
    const double a = quantity(achieved, p.quantity);
    const bool ok = p.update == Update::angle
                        ? std::abs(t - a) <= options.angle_tolerance_deg
                        : std::abs(std::log(t / a)) <= std::log1p(options.ratio_tolerance);
    if (!ok) {
      return false;
    }
  }
  return true;
}

// Sets a parameter, kept inside its schema range; records the path when it had to be limited.
void setLimited(EmotionProfile& profile, const std::string& path, double value,
                std::vector<std::string>& atLimit) {
  const ProfileKey& key = schemaKey(path);
  const double limited = std::clamp(value, key.min, key.max);
  if (limited != value && std::find(atLimit.begin(), atLimit.end(), path) == atLimit.end()) {
    atLimit.push_back(path);
  }
  key.set(profile, limited);
}

void initialEstimate(EmotionProfile& profile, const StyleChange& target,
                     std::vector<std::string>& atLimit) {
  for (const FittedParameter& p : kFitted) {
    double value = quantity(target, p.quantity);
    if (p.update == Update::sharpness) {
      value = kSharpnessGain * std::log(value);
    }
    setLimited(profile, p.path, value, atLimit);
  }
  // The head is carried by the spine: its own offset is what remains.
  setLimited(profile, "/posture/head/pitch_deg", target.head_pitch_deg - target.spine_pitch_deg,
             atLimit);
}

void correct(EmotionProfile& profile, const StyleChange& target, const StyleChange& achieved,
             std::vector<std::string>& atLimit) {
  for (const FittedParameter& p : kFitted) {
    const double current = *schemaKey(p.path).get(profile);
    const double t = quantity(target, p.quantity);
    const double a = quantity(achieved, p.quantity);
    double next = current;
    switch (p.update) {
    case Update::ratio: next = current * t / a; break;
    case Update::angle: next = current + (t - a); break;
    case Update::sharpness: next = current + kSharpnessGain * std::log(t / a); break;
    }
    setLimited(profile, p.path, next, atLimit);
  }
}

} // namespace

Result<StyleChange> styleChangeOf(const Take& neutral, const EmotionProfile& profile) {
  Result<EmotionResult> output = applyEmotion(neutral.prepared, profile, ChainOptions{});
  if (!output) {
    return output.error();
  }
  return measureStyleChange(neutral.measures, measureOutput(neutral, output->clip, output->warp));
}

Result<CalibrationResult> calibrateProfile(const Take& neutral, const StyleChange& target,
                                           const EmotionProfile& start,
                                           const CalibrationOptions& options) {
  CalibrationResult result;
  result.profile = start;
  initialEstimate(result.profile, target, result.at_limit);
  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    Result<StyleChange> achieved = styleChangeOf(neutral, result.profile);
    if (!achieved) {
      return achieved.error();
    }
    result.achieved = achieved.value();
    if (withinTolerance(target, result.achieved, options)) {
      result.converged = true;
      return result;
    }
    if (result.iterations < options.max_iterations) {
      correct(result.profile, target, result.achieved, result.at_limit);
    }
  }
  result.iterations = options.max_iterations;
  return result;
}

EmotionProfile medianProfile(const std::vector<EmotionProfile>& profiles,
                             const EmotionProfile& base) {
  EmotionProfile out = base;
  for (const ProfileKey& key : profileSchema()) {
    if (key.kind != KeyKind::number) {
      continue;
    }
    std::vector<double> values;
    for (const EmotionProfile& p : profiles) {
      if (const std::optional<double> v = key.get(p)) {
        values.push_back(*v);
      }
    }
    if (values.empty()) {
      continue;
    }
    std::sort(values.begin(), values.end());
    const size_t mid = values.size() / 2;
    key.set(out, values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]));
  }
  return out;
}

} // namespace emotionize
