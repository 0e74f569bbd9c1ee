#pragma once
// What the preview draws and plays: one input's animation as the source ("neutral", row 0)
// and every emotional variant, each with its own clip, time warp and segmentation. Filled by
// the pipeline from its typed results (pipeline/process_input.cpp) or, for `emotionize
// preview REPORT.json`, from a report and the files it names (preview/report_source.hpp).
//
// Space and units: clips as everywhere (metres, +Y up); each row's mapping indexes its own
// clip's skeleton (a glTF output read back may number joints differently from the source).
// warp maps the row's output frames to source frames (the identity for row 0); segmentation
// is in the row's own frames (warpSegmentation of the source's), its main_effector_joint a
// joint of the row's clip.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/time_warp.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

// The report's measured changes of one variant against the source (emotion/measure.hpp):
// ratios after / before (unset where the report has null) and posture differences in degrees.
struct MeasuredChange {
  std::optional<double> duration_ratio;
  std::optional<double> effector_speed_ratio;
  std::array<std::optional<double>, 3> range_ratio; // by RangeCategory A, B, C
  double head_pitch_change_deg = 0.0;
  double spine_pitch_change_deg = 0.0;
};

// The name of row 0, the input itself.
inline constexpr const char* kSourceRowName = "input (neutral)";

struct PreviewRow {
  std::string name; // kSourceRowName for the source, else the emotion's name
  Clip clip;
  HumanoidMapping mapping;
  TimeWarp warp;
  Segmentation segmentation;
  std::optional<MeasuredChange> change; // unset for the source row
  std::vector<unsigned char> gltf;      // the row as a glTF/GLB file, for the player
};

struct PreviewInput {
  std::string input_name;       // the input file's name, for captions ("walk.bvh")
  std::vector<PreviewRow> rows; // the source first, then the variants in the report's order
};

// The identity warp of a clip (row 0).
[[nodiscard]] TimeWarp identityWarp(const Clip& clip);

} // namespace emotionize
