// include/emotionize/batch.hpp over pipeline/convert.hpp and pipeline/interrupt.hpp. The
// public ConvertOptions is the API's own (it stays stable while the pipeline's changes), so
// each option is handed over here.

#include <emotionize/batch.hpp>

#include "pipeline/convert.hpp"
#include "pipeline/interrupt.hpp"

namespace emotionize::api {
namespace {

emotionize::ConvertOptions internalOptions(const ConvertOptions& options) {
  emotionize::ConvertOptions o;
  o.inputs = options.inputs;
  o.emotions = options.emotions;
  o.intensity = options.intensity;
  o.only = options.only;
  o.skip = options.skip;
  o.out_dir = options.out_dir;
  o.name_pattern = options.name_pattern;
  o.format = options.format;
  o.up = options.up;
  o.clip_name = options.clip_name;
  o.combine = options.combine;
  o.body_mesh = options.body_mesh;
  o.bvh_scale = options.bvh_scale;
  o.map_file = options.map_file;
  o.character_file = options.character_file;
  o.constraints = options.constraints;
  o.keep_path = options.keep_path;
  o.quality_errors = options.quality_errors;
  o.jobs = options.jobs;
  o.shard = options.shard;
  o.dry_run = options.dry_run;
  o.preview = options.preview;
  o.preview_clip = options.preview_clip;
  return o;
}

emotionize::ProgressStyle internalStyle(ProgressStyle style) {
  switch (style) {
  case ProgressStyle::live: return emotionize::ProgressStyle::live;
  case ProgressStyle::silent: return emotionize::ProgressStyle::silent;
  case ProgressStyle::lines: break;
  }
  return emotionize::ProgressStyle::lines;
}

} // namespace

ConvertOutcome convertFiles(const ConvertOptions& options, std::istream& standardInput,
                            ProgressStyle progress) {
  const emotionize::ConvertOutcome outcome =
      runConvert(internalOptions(options), standardInput, internalStyle(progress));
  const BatchSummary& summary = outcome.summary;
  return {outcome.usage_error,   summary.converted, summary.input_failed,
          summary.output_failed, summary.skipped,   summary.not_started};
}

bool installInterruptHandling() {
  return emotionize::installInterruptHandling();
}

void endIfInterrupted() {
  emotionize::endIfInterrupted();
}

} // namespace emotionize::api
