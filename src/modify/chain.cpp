#include "modify/chain.hpp"

#include <cmath>
#include <optional>

#include "emotion/measure.hpp"
#include "emotion/profile_schema.hpp"
#include "modify/hinge_limits.hpp"
#include "modify/posture.hpp"
#include "modify/range.hpp"
#include "modify/speed.hpp"

namespace emotionize {
namespace {

std::string_view categoryLabel(PeriodCategory category) {
  switch (category) {
  case PeriodCategory::outgoing: return "outgoing";
  case PeriodCategory::incoming: return "incoming";
  case PeriodCategory::hold: return "hold";
  }
  return "hold";
}

Status checkSegmentation(const Segmentation& segmentation, int frameCount) {
  const auto& periods = segmentation.periods;
  if (periods.empty()) {
    return Error{"segmentation", "no periods; expected periods tiling the clip's " +
                                     std::to_string(frameCount) + " frames"};
  }
  int expectedStart = 0;
  for (size_t i = 0; i < periods.size(); ++i) {
    const Period& p = periods[i];
    if (p.start_frame != expectedStart || p.end_frame < p.start_frame ||
        (p.end_frame == p.start_frame && frameCount > 1)) {
      return Error{"segmentation: periods[" + std::to_string(i) + "]",
                   "frames " + std::to_string(p.start_frame) + ".." + std::to_string(p.end_frame) +
                       " do not continue the tiling at frame " + std::to_string(expectedStart)};
    }
    expectedStart = p.end_frame;
  }
  if (expectedStart != frameCount - 1) {
    return Error{"segmentation", "periods end at frame " + std::to_string(expectedStart) +
                                     ", expected the clip's last frame " +
                                     std::to_string(frameCount - 1)};
  }
  return {};
}

double rounded(double value) {
  return std::round(value * 1e4) / 1e4;
}

nlohmann::ordered_json periodReport(const Clip& source, const Segmentation& segmentation,
                                    const TimeWarp& warp, double start_time_s) {
  nlohmann::ordered_json periods = nlohmann::ordered_json::array();
  for (const Period& p : segmentation.periods) {
    const double outStart = start_time_s + outputFrameOf(warp, p.start_frame) / warp.output_fps;
    const double outEnd = start_time_s + outputFrameOf(warp, p.end_frame) / warp.output_fps;
    const double sourceLength = (p.end_frame - p.start_frame) / source.fps;
    const double outputLength = outEnd - outStart;
    periods.push_back({{"category", categoryLabel(p.category)},
                       {"source_start_s", rounded(source.timeOf(p.start_frame))},
                       {"source_end_s", rounded(source.timeOf(p.end_frame))},
                       {"output_start_s", rounded(outStart)},
                       {"output_end_s", rounded(outEnd)},
                       {"time_factor", outputLength > 0.0 ? nlohmann::ordered_json(rounded(
                                                                sourceLength / outputLength))
                                                          : nlohmann::ordered_json(nullptr)}});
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

// `clipMeasurements` is null when the caller has not measured (nor validated) the input clip.
Result<EmotionResult> runChain(const Clip& clip, const HumanoidMapping& mapping,
                               const Segmentation& segmentation, const EmotionProfile& profile,
                               const ChainOptions& options,
                               const ClipMeasurements* clipMeasurements) {
  if (!(options.intensity >= 0.0 && options.intensity <= 2.0)) {
    return Error{"--intensity",
                 "expected a number in [0, 2], got " + std::to_string(options.intensity)};
  }
  if (!(options.output_fps >= 0.0) || !std::isfinite(options.output_fps)) {
    return Error{"output fps", "expected 0 (the input's) or a positive number, got " +
                                   std::to_string(options.output_fps)};
  }
  // With measurements the caller has validated the clip (chain.hpp); not checked again.
  if (clipMeasurements == nullptr) {
    if (const auto problem = clip.validate()) {
      return Error{clip.name, *problem};
    }
  }
  if (Status status = checkSegmentation(segmentation, clip.frameCount()); !status) {
    return status.error();
  }
  const EmotionProfile scaled = scaleIntensity(profile, options.intensity);
  const auto runs = [&](Domain d) { return options.domains.contains(d); };

  const double fps = options.output_fps > 0.0 ? options.output_fps : clip.fps;
  std::optional<ClipMeasurements> measuredHere;
  if (clipMeasurements == nullptr) {
    measuredHere = measureClip(clip, mapping, segmentation); // only once the clip is valid
    clipMeasurements = &*measuredHere;
  }
  EmotionResult result;
  std::optional<ClipMeasurements> measuredAfter;
  if (fps == clip.fps && isIdentity(scaled)) {
    // Exact shortcut: the identity chain at the input's rate is the input itself.
    result.clip = clip;
    result.warp = identityWarp(clip);
  } else {
    Clip work = clip;
    if (runs(Domain::range)) {
      applyRange(work, mapping, segmentation, scaled.range);
    }
    if (runs(Domain::posture)) {
      applyPosture(work, mapping, scaled.posture);
    }
    if (runs(Domain::range) || runs(Domain::posture)) {
      limitHinges(work, measureHingeLimits(clip, mapping));
    }
    const SpeedSettings speed = runs(Domain::speed) ? scaled.speed : SpeedSettings{};
    result.warp = buildTimeWarp(work, mapping, segmentation, speed, fps);
    result.clip = resampleClip(work, result.warp);
    measuredAfter = measureClip(result.clip, mapping, warpSegmentation(segmentation, result.warp));
  }
  const ClipMeasurements& after = measuredAfter ? *measuredAfter : *clipMeasurements;
  nlohmann::ordered_json domains = nlohmann::ordered_json::array();
  for (const Domain d : {Domain::range, Domain::posture, Domain::speed}) {
    if (runs(d)) {
      domains.push_back(domainName(d));
    }
  }
  nlohmann::ordered_json& report = result.report;
  report["profile"] = {
      {"name", profile.name}, {"file", profile.file.string()}, {"source", profile.source}};
  report["intensity"] = options.intensity;
  report["domains"] = domains;
  report["fps"] = {{"before", clip.fps}, {"after", fps}};
  report["duration_s"] = {{"before", rounded(clip.duration())},
                          {"after", rounded(result.clip.duration())}};
  report["periods"] = periodReport(clip, segmentation, result.warp, clip.start_time_s);
  report["measured"] = compareMeasurements(*clipMeasurements, after);
  return result;
}

} // namespace

std::string_view domainName(Domain domain) {
  switch (domain) {
  case Domain::speed: return "speed";
  case Domain::range: return "range";
  case Domain::posture: return "posture";
  }
  return "speed";
}

Result<EmotionResult> applyEmotion(const Clip& clip, const HumanoidMapping& mapping,
                                   const Segmentation& segmentation, const EmotionProfile& profile,
                                   const ChainOptions& options) {
  return runChain(clip, mapping, segmentation, profile, options, nullptr);
}

Result<EmotionResult> applyEmotion(const Clip& clip, const HumanoidMapping& mapping,
                                   const Segmentation& segmentation, const EmotionProfile& profile,
                                   const ChainOptions& options,
                                   const ClipMeasurements& clipMeasurements) {
  return runChain(clip, mapping, segmentation, profile, options, &clipMeasurements);
}

} // namespace emotionize
