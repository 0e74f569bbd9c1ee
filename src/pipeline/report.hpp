#pragma once
// The report document (docs/report.md, schema docs/report.schema.json): what emotionize found in
// one input file and, per animation, what it did.
//
//   {"schema": "emotionize-report/1",
//    "input": {"path": "walk.bvh", "format": "bvh"},
//    "mapping": <mappingToJson>,
//    "animations": [{"name", "fps", "frames", "duration_s", "start_s",
//                    "main_effector", "periods", "foot_contacts",   (segmentationToJson)
//                    "emotions": {...}}]}
// "emotions" is an object keyed by emotion name: what the modifier chain and the constraint pass
// did for each variant (pipeline/report_json.hpp); empty for `emotionize segment`.
//
// formatReport gives the text that is written: two-space indentation, keys in the order above
// (insertion order, never sorted), every non-integer number rounded to 6 significant digits
// (printed in the shortest form that reads back as that rounded value), integers as integers,
// and a final newline; bytes of names that are not UTF-8 become U+FFFD. The same document always
// gives the same bytes, so golden files diff cleanly.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/perceptual_change.hpp"
#include "core/clip.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "quality/motion_quality.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

inline constexpr const char* kReportSchema = "emotionize-report/1";

// One emotional variant of an animation.
struct ReportEmotion {
  std::string name;      // the key in "emotions"
  std::string output;    // the variant's file name (beside the report, so both can move)
  std::string animation; // the variant's animation name in that file
  EmotionSummary summary;
  std::optional<ConstraintResult> constraints; // unset when the pass was not asked for
  std::optional<MotionQuality> quality;        // quality/motion_quality.hpp
  FeatureVector perceptual{}; // source -> written output (analysis/perceptual_change.hpp)
};

struct ReportAnimation {
  const Clip* clip = nullptr;
  const Segmentation* segmentation = nullptr;
  std::vector<ReportEmotion> emotions = {};
};

// `mapping` is the mapping section (mappingToJson); animations without a clip or a
// segmentation are skipped.
// input.format is the file's extension in lower case without the dot ("bvh", "gltf", "glb").
[[nodiscard]] nlohmann::ordered_json buildReport(const std::filesystem::path& input,
                                                 const nlohmann::ordered_json& mapping,
                                                 const std::vector<ReportAnimation>& animations);

[[nodiscard]] std::string formatReport(const nlohmann::ordered_json& report);

} // namespace emotionize
