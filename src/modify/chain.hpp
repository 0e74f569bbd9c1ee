#pragma once
// The modifier chain for one emotion: range, then posture, then speed (a fixed order: the
// time warp comes last so it resamples the modified poses). Pure: the input clip is not
// changed, and the output keeps its skeleton and name.
//
// The profile applied is the base with the section for the clip's action class over it
// (profileForAction; the class is the segmentation's). Acting modifiers run after posture:
// trunk flexion, shoulders, arm carriage, then the stride (locomotion only, and not with
// keep_path) before the time warp.
//
// Intensity (0 to 2) scales the profile from the identity first (scaleIntensity); at 0, or
// with the neutral profile, the output's joint transforms equal the input's (within 1e-6).
// `domains` runs part of the chain (--only / --skip); a skipped speed still resamples when
// output_fps differs from the input's.
//
// What the chain did is measured from the clips (emotion/measure.hpp), not echoed from the
// profile, and returned as an EmotionSummary; pipeline/report_json.hpp writes it into the
// report (docs/report.md).

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "emotion/measure.hpp"
#include "emotion/prepared_clip.hpp"
#include "emotion/profile.hpp"
#include "modify/stride.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// The chain's modifiers, for --only / --skip, in chain order.
enum class Domain { range, posture, trunk, shoulders, arms, stride, speed };
inline constexpr Domain kAllDomains[] = {Domain::range,     Domain::posture, Domain::trunk,
                                         Domain::shoulders, Domain::arms,    Domain::stride,
                                         Domain::speed};

[[nodiscard]] std::string_view domainName(Domain domain); // "speed"

struct ChainOptions {
  double intensity = 1.0; // [0, 2]
  std::set<Domain> domains{std::begin(kAllDomains), std::end(kAllDomains)};
  double output_fps = 0.0; // 0 = the input's fps
  // --keep-path: the stride leaves root travel and footprints as the source's.
  bool keep_path = false;
};

// One period of the source and where the output shows it; times in seconds on each clip's own
// axis (the output starts where the source does).
struct PeriodTiming {
  PeriodCategory category = PeriodCategory::hold;
  double source_start_s = 0.0;
  double source_end_s = 0.0;
  double output_start_s = 0.0;
  double output_end_s = 0.0;
  std::optional<double> time_factor; // source duration / output duration; unset for 0 s output
};

// What one run of the chain did, for the report.
struct EmotionSummary {
  std::string profile_name;
  std::string profile_file; // empty for a profile made in memory
  std::string profile_source;
  // The clip's action class and whether the profile had a section for it (else the base
  // alone was applied).
  ActionClass action_class = ActionClass::gesture;
  bool section_applied = false;
  double intensity = 1.0;
  std::vector<Domain> domains; // those that ran, in chain order (range, posture, speed)
  double fps_before = 0.0;
  double fps_after = 0.0;
  double duration_before_s = 0.0;
  double duration_after_s = 0.0;
  std::vector<PeriodTiming> periods; // one per source period
  ClipMeasurements measured_before;  // the input's (PreparedClip::measured)
  ClipMeasurements measured_after;   // the output's, on the source's periods carried through
};

struct EmotionResult {
  Clip clip;
  TimeWarp warp; // output frame -> source frame
  // The stride's shift of the body per source frame (modify/stride.hpp); the constraint pass
  // plants the feet on the footprints it moves. Empty when the stride did not run.
  StrideShift stride;
  EmotionSummary summary;
};

// Errors: intensity or output_fps out of range. The clip's validity and segmentation are
// PreparedClip's guarantees (emotion/prepared_clip.hpp).
[[nodiscard]] Result<EmotionResult>
applyEmotion(const PreparedClip& input, const EmotionProfile& profile, const ChainOptions& options);

} // namespace emotionize
