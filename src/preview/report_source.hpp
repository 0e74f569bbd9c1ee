#pragma once
// The preview's input for `emotionize preview REPORT.json`: rebuilt from a report
// (docs/report.md) and the files it names, without converting again.
//
// From the report it reads only: input.path; mapping.roles.<role>.joint and mapping.frame;
// per animation name, fps, start_s, main_effector, periods (frames, category) and
// foot_contacts (frames); per emotion (in the report's order) output, fps.after,
// periods[].output_start_s / output_end_s and measured. The input is read again (from
// input.path as given, else relative to the report's folder, or from `input` when set) for the
// source row, resampled as the conversion resamples a clip keyed sparser than 30 fps
// (modify/dense_clip.hpp), so the report's frames index it; each variant is read back from its
// output (beside the report) with the glTF reader, and its joints found by name.
//
// The report keeps each variant's time warp only at period boundaries, so the warp is rebuilt
// piecewise linear between them: exact at every boundary, and within a period the matched
// moments may sit a little off the ones a --preview run draws when the profile shapes the
// acceleration.

#include <filesystem>
#include <string>

#include "core/result.hpp"
#include "io/motion_reader.hpp"
#include "preview/preview_input.hpp"

namespace emotionize {

struct ReportPreviewOptions {
  std::filesystem::path input; // empty = the report's input.path
  std::string clip;            // the animation to preview; empty = the first
  ReadOptions read;            // for the input (--bvh-scale)
};

// Errors name the report (with the JSON path) or the file that could not be read.
[[nodiscard]] Result<PreviewInput> previewFromReport(const std::filesystem::path& report,
                                                     const ReportPreviewOptions& options);

// The warp through (source_frame[i], output_frame[i]) knots (increasing), linear between them,
// for `outputFrames` output frames at `outputFps` over a source of `sourceFrames` frames.
[[nodiscard]] TimeWarp piecewiseLinearWarp(const std::vector<double>& sourceKnots,
                                           const std::vector<double>& outputKnots, int sourceFrames,
                                           int outputFrames, double outputFps);

} // namespace emotionize
