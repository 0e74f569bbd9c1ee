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
// "emotions" is an object keyed by emotion name, filled by the modifier stage; buildReport
// copies what the caller passes (an empty object by default).
//
// formatReport gives the text that is written: two-space indentation, keys in the order above
// (insertion order, never sorted), every non-integer number rounded to 6 significant digits
// (printed in the shortest form that reads back as that rounded value), integers as integers,
// and a final newline; bytes of names that are not UTF-8 become U+FFFD. The same document always
// gives the same bytes, so golden files diff cleanly.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/clip.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

inline constexpr const char* kReportSchema = "emotionize-report/1";

struct ReportAnimation {
  const Clip* clip = nullptr;
  const Segmentation* segmentation = nullptr;
  nlohmann::ordered_json emotions = nlohmann::ordered_json::object();
};

// `mapping` is the mapping section (mappingToJson); animations without a clip or a
// segmentation are skipped.
// input.format is the file's extension in lower case without the dot ("bvh", "gltf", "glb").
[[nodiscard]] nlohmann::ordered_json buildReport(const std::filesystem::path& input,
                                                 const nlohmann::ordered_json& mapping,
                                                 const std::vector<ReportAnimation>& animations);

[[nodiscard]] std::string formatReport(const nlohmann::ordered_json& report);

} // namespace emotionize
