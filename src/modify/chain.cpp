#include "modify/chain.hpp"

#include <cmath>
#include <optional>

#include "emotion/measure.hpp"
#include "emotion/profile_schema.hpp"
#include "modify/arm_carriage.hpp"
#include "modify/hinge_limits.hpp"
#include "modify/posture.hpp"
#include "modify/range.hpp"
#include "modify/shoulder_offset.hpp"
#include "modify/speed.hpp"
#include "modify/stride.hpp"
#include "modify/trunk_flexion.hpp"

namespace emotionize {
namespace {

std::vector<PeriodTiming> periodTimings(const Clip& source, const Segmentation& segmentation,
                                        const TimeWarp& warp, double start_time_s) {
  std::vector<PeriodTiming> periods;
  for (const Period& p : segmentation.periods) {
    PeriodTiming timing;
    timing.category = p.category;
    timing.source_start_s = source.timeOf(p.start_frame);
    timing.source_end_s = source.timeOf(p.end_frame);
    timing.output_start_s = start_time_s + outputFrameOf(warp, p.start_frame) / warp.output_fps;
    timing.output_end_s = start_time_s + outputFrameOf(warp, p.end_frame) / warp.output_fps;
    const double sourceLength = (p.end_frame - p.start_frame) / source.fps;
    const double outputLength = timing.output_end_s - timing.output_start_s;
    if (outputLength > 0.0) {
      timing.time_factor = sourceLength / outputLength;
    }
    periods.push_back(timing);
  }
  return periods;
}

// Every number of the schema at its identity value (1 for factors, 0 for offsets and
// sharpness; an override set to 1 scales like none): the chain would change nothing.
bool isIdentity(const EmotionProfile& profile) {
  for (const ProfileKey& key : profileSchema()) {
    if (key.kind != KeyKind::number) {
      continue;
    }
    const double identity = key.rule == IntensityRule::power ? 1.0 : 0.0;
    if (const std::optional<double> value = key.get(profile); value && *value != identity) {
      return false;
    }
  }
  return true;
}

TimeWarp identityWarp(const Clip& clip) {
  TimeWarp warp;
  warp.output_fps = clip.fps;
  warp.source_frame.resize(static_cast<size_t>(clip.frameCount()));
  for (size_t k = 0; k < warp.source_frame.size(); ++k) {
    warp.source_frame[k] = static_cast<double>(k);
  }
  return warp;
}

} // namespace

std::string_view domainName(Domain domain) {
  switch (domain) {
  case Domain::range: return "range";
  case Domain::posture: return "posture";
  case Domain::trunk: return "trunk";
  case Domain::shoulders: return "shoulders";
  case Domain::arms: return "arms";
  case Domain::stride: return "stride";
  case Domain::speed: return "speed";
  }
  return "speed";
}

Result<EmotionResult> applyEmotion(const PreparedClip& input, const EmotionProfile& profile,
                                   const ChainOptions& options) {
  if (!(options.intensity >= 0.0 && options.intensity <= 2.0)) {
    return Error{"--intensity",
                 "expected a number in [0, 2], got " + std::to_string(options.intensity)};
  }
  if (!(options.output_fps >= 0.0) || !std::isfinite(options.output_fps)) {
    return Error{"output fps", "expected 0 (the input's) or a positive number, got " +
                                   std::to_string(options.output_fps)};
  }
  const Clip& clip = input.clip();
  const HumanoidMapping& mapping = input.mapping();
  const Segmentation& segmentation = input.segmentation();
  const ActionClass action = segmentation.action.action;
  const EmotionProfile scaled =
      scaleIntensity(profileForAction(profile, action), options.intensity);
  const ActingSettings& acting = scaled.acting;
  const auto runs = [&](Domain d) { return options.domains.contains(d); };

  const double fps = options.output_fps > 0.0 ? options.output_fps : clip.fps;
  EmotionResult result;
  EmotionSummary& summary = result.summary;
  summary.measured_before = input.measured();
  if (fps == clip.fps && isIdentity(scaled)) {
    // Exact shortcut: the identity chain at the input's rate is the input itself.
    result.clip = clip;
    result.warp = identityWarp(clip);
    summary.measured_after = input.measured();
  } else {
    Clip work = clip;
    if (runs(Domain::range)) {
      applyRange(work, mapping, segmentation, scaled.range);
    }
    if (runs(Domain::posture)) {
      applyPosture(work, mapping, scaled.posture);
    }
    if (runs(Domain::trunk)) {
      applyTrunkFlexion(work, mapping, acting.trunk_flexion_deg);
    }
    if (runs(Domain::shoulders)) {
      applyShoulderOffset(work, mapping, acting.shoulder_elevation_deg,
                          acting.shoulder_protraction_deg);
    }
    const std::vector<HingeLimit> hinges = measureHingeLimits(clip, mapping);
    if (runs(Domain::arms)) {
      applyArmCarriage(work, mapping, hinges, acting.elbow_flexion_deg, acting.arm_abduction_deg);
    }
    limitHinges(work, hinges);
    const SpeedSettings speed = runs(Domain::speed) ? scaled.speed : SpeedSettings{};
    result.warp = buildTimeWarp(work, mapping, segmentation, speed, fps);
    // After the warp is built: the stride changes where the body goes, not its timing (the
    // warp's shaping reads the main effector, often a foot, whose path the stride changes).
    if (runs(Domain::stride) && action == ActionClass::locomotion && !options.keep_path) {
      result.stride = applyStride(work, mapping, segmentation, hinges, acting.stride_factor);
    }
    result.clip = resampleClip(work, result.warp);
    summary.measured_after =
        measureClip(result.clip, mapping, warpSegmentation(segmentation, result.warp));
  }
  for (const Domain d : kAllDomains) {
    if (runs(d)) {
      summary.domains.push_back(d);
    }
  }
  summary.profile_name = profile.name;
  summary.profile_file = profile.file.string();
  summary.profile_source = profile.source;
  summary.action_class = action;
  summary.section_applied = profile.section(action).present;
  summary.intensity = options.intensity;
  summary.fps_before = clip.fps;
  summary.fps_after = fps;
  summary.duration_before_s = clip.duration();
  summary.duration_after_s = result.clip.duration();
  summary.periods = periodTimings(clip, segmentation, result.warp, clip.start_time_s);
  return result;
}

} // namespace emotionize
