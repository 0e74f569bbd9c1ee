#pragma once
// The modifier chain for one emotion: range, then posture, then speed (a fixed order: the
// time warp comes last so it resamples the modified poses). Pure: the input clip is not
// changed, and the output keeps its skeleton and name.
//
// Intensity (0 to 2) scales the profile from the identity first (scaleIntensity); at 0, or
// with the neutral profile, the output's joint transforms equal the input's (within 1e-6).
// `domains` runs part of the chain (--only / --skip); a skipped speed still resamples when
// output_fps differs from the input's.
//
// The report is measured from the clips (emotion/measure.hpp), not echoed from the profile:
//   profile {name, file, source}, intensity, domains, fps and duration before/after,
//   periods [{category, source_start_s, source_end_s, output_start_s, output_end_s,
//             time_factor (source duration / output duration)}],
//   measured {tempo, range, posture} (see compareMeasurements).

#include <set>

#include <nlohmann/json.hpp>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "emotion/measure.hpp"
#include "emotion/profile.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

enum class Domain { speed, range, posture };

[[nodiscard]] std::string_view domainName(Domain domain); // "speed"

struct ChainOptions {
  double intensity = 1.0; // [0, 2]
  std::set<Domain> domains = {Domain::speed, Domain::range, Domain::posture};
  double output_fps = 0.0; // 0 = the input's fps
};

struct EmotionResult {
  Clip clip;
  TimeWarp warp; // output frame -> source frame
  nlohmann::ordered_json report;
};

// Errors: intensity or output_fps out of range, a segmentation that does not tile the clip,
// an invalid input clip (where = the clip's name).
[[nodiscard]] Result<EmotionResult> applyEmotion(const Clip& clip, const HumanoidMapping& mapping,
                                                 const Segmentation& segmentation,
                                                 const EmotionProfile& profile,
                                                 const ChainOptions& options);

// The same with the input clip's measurements already taken (measureClip(clip, mapping,
// segmentation), emotion/measure.hpp): the measured report compares against them, so a caller
// running several emotions over one clip measures the clip once. Such a caller has also
// validated the clip: here it must already pass Clip::validate(), which is not run again (it
// reads every value, once per emotion), so an invalid clip is not reported. Other errors as
// above.
[[nodiscard]] Result<EmotionResult> applyEmotion(const Clip& clip, const HumanoidMapping& mapping,
                                                 const Segmentation& segmentation,
                                                 const EmotionProfile& profile,
                                                 const ChainOptions& options,
                                                 const ClipMeasurements& clipMeasurements);

} // namespace emotionize
