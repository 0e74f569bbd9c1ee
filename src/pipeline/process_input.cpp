#include "pipeline/process_input.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "core/file_identity.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/atomic_file.hpp"
#include "io/gltf_source.hpp"
#include "mapping/mapping_json.hpp"
#include "modify/constraints.hpp"
#include "pipeline/dense_clip.hpp"
#include "pipeline/interrupt.hpp"
#include "pipeline/report.hpp"
#include "quality/limits.hpp"
#include "quality/motion_quality.hpp"
#include "segment/segment_settings.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

// What one animation of the input needs through every emotion.
struct AnimationWork {
  PreparedClip prepared;
  AnimationSettings settings; // from the character file
};

FileOutcome inputFailed(std::string reason) {
  return {FileOutcome::Kind::input_failed, std::move(reason), {}};
}

Status writeOutput(const fs::path& path, std::span<const unsigned char> bytes) {
  const auto ticket = beginWrite();
  if (!ticket) {
    return Error{path.string(), "not written: the run was interrupted"};
  }
  return writeFileAtomically(path, bytes);
}

Result<AnimationWork> prepareAnimation(Clip clip, const fs::path& input, const ConvertPlan& plan) {
  AnimationSettings settings = settingsFor(plan.character, clip.name);
  Result<PreparedClip> prepared =
      prepareClip(std::move(clip), plan.character.mapping, segmentOptionsFor(settings));
  if (!prepared) {
    return prepared.error();
  }
  for (const std::string& warning : prepared->mapping().warnings) {
    spdlog::warn("{}: {}: {}", input.string(), prepared->clip().name, warning);
  }
  return AnimationWork{std::move(prepared.value()), std::move(settings)};
}

// The motion quality of one variant, for its report entry; breaches are warnings, or with
// --quality-errors the error that fails the input.
Result<MotionQuality> checkQuality(const EmotionResult& result, const PreparedClip& prepared,
                                   const std::string& where, bool breachesAreErrors) {
  MotionQuality quality = measureMotionQuality(prepared.clip(), result.clip, result.warp,
                                               prepared.mapping(), prepared.segmentation());
  const std::vector<QualityBreach> breaches = qualityBreaches(quality);
  if (breaches.empty()) {
    return quality;
  }
  std::string list;
  for (const QualityBreach& breach : breaches) {
    list += (list.empty() ? "" : "; ") + describeBreach(breach);
  }
  if (breachesAreErrors) {
    return Error{where, "motion quality (--quality-errors): " + list};
  }
  spdlog::warn("{}: motion quality: {}", where, list);
  return quality;
}

// The variant of every animation for one emotion; its report entries go into `sections`.
Result<std::vector<Clip>> applyToAll(const std::vector<AnimationWork>& work,
                                     const EmotionChoice& emotion, const fs::path& output,
                                     const ConvertPlan& plan,
                                     std::vector<ReportAnimation>& sections) {
  std::vector<Clip> clips;
  for (std::size_t a = 0; a < work.size(); ++a) {
    const PreparedClip& prepared = work[a].prepared;
    Result<EmotionResult> result = applyEmotion(prepared, emotion.profile, plan.chain);
    if (!result) {
      return Error{result.error().where, "emotion '" + emotion.name + "': " + result.error().what};
    }
    // The output's name alone: it lies beside the report, so both can move.
    ReportEmotion entry{emotion.name, output.filename().string(), std::move(result->summary), {}};
    if (plan.constraints) {
      entry.constraints =
          applyConstraints(result->clip, prepared.clip(), result->warp, prepared.mapping(),
                           prepared.segmentation(), work[a].settings.effector_targets);
    }
    Result<MotionQuality> quality = checkQuality(
        *result, prepared, output.string() + ": " + prepared.clip().name, plan.quality_errors);
    if (!quality) {
      return quality.error();
    }
    entry.quality = std::move(quality.value());
    sections[a].emotions.push_back(std::move(entry));
    clips.push_back(std::move(result->clip));
  }
  return clips;
}

// The files a glTF names (buffers, images) are known once it is read; checked before any write.
Status checkExternalFiles(const MotionFile& file, const OutputPaths& outputs) {
  ReadFiles read;
  for (const fs::path& external : file.external_files) {
    read.add(external, "a buffer or image file of " + file.path.string());
  }
  std::vector<fs::path> all = outputs.variants;
  all.push_back(outputs.report);
  for (const fs::path& output : all) {
    if (Status free = read.checkOutput(output, "choose another --name-pattern or -o/--out-dir");
        !free) {
      return free;
    }
  }
  return {};
}

} // namespace

FileOutcome processInput(const fs::path& input, const OutputPaths& outputs,
                         const ConvertPlan& plan) {
  Result<MotionFile> file = readMotionFile(input, plan.read);
  if (!file) {
    return inputFailed(file.error().message());
  }
  for (const std::string& note : file->notes) {
    spdlog::debug("{}: {}", input.string(), note);
  }
  if (file->clips.empty()) {
    return inputFailed(input.string() + ": the file holds no animation");
  }
  if (Status free = checkExternalFiles(*file, outputs); !free) {
    return inputFailed(free.error().message());
  }
  for (Clip& clip : file->clips) {
    if (std::optional<Clip> dense = densified(clip)) {
      spdlog::info("{}: {}: keyed at {:.4g} fps, sparser than {:.4g} fps; resampled at {:.4g} fps "
                   "for the time warp (the output keeps that rate)",
                   input.string(), clip.name, clip.fps, kMinClipFps, dense->fps);
      clip = std::move(*dense);
    }
  }

  std::vector<AnimationWork> work;
  for (Clip& clip : file->clips) {
    Result<AnimationWork> prepared = prepareAnimation(std::move(clip), input, plan);
    if (!prepared) {
      return inputFailed(prepared.error().message());
    }
    work.push_back(std::move(prepared.value()));
  }
  std::vector<ReportAnimation> sections;
  for (const AnimationWork& animation : work) {
    sections.push_back({&animation.prepared.clip(), &animation.prepared.segmentation(), {}});
  }

  // Everything is computed and encoded before the first write, so a failing emotion or clip
  // leaves no partial set of outputs behind.
  const GltfWriteOptions writeOptions{containerFor(input, plan), plan.body_mesh};
  std::vector<std::vector<unsigned char>> encoded;
  for (std::size_t e = 0; e < plan.emotions.size(); ++e) {
    Result<std::vector<Clip>> clips =
        applyToAll(work, plan.emotions[e], outputs.variants[e], plan, sections);
    if (!clips) {
      return inputFailed(clips.error().message());
    }
    Result<std::vector<unsigned char>> bytes =
        encodeGltf(clips.value(), file->gltf.get(), writeOptions);
    if (!bytes) {
      return inputFailed(bytes.error().message());
    }
    encoded.push_back(std::move(bytes.value()));
  }
  const PreparedClip& first = work.front().prepared;
  const std::string report = formatReport(
      buildReport(input, mappingToJson(first.mapping(), first.clip().skeleton), sections));

  FileOutcome outcome;
  if (plan.dry_run) {
    outcome.written = outputs.variants;
    outcome.written.push_back(outputs.report);
    return outcome;
  }
  const auto* reportBytes = reinterpret_cast<const unsigned char*>(report.data());
  encoded.emplace_back(reportBytes, reportBytes + report.size());
  std::vector<fs::path> targets = outputs.variants;
  targets.push_back(outputs.report);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (Status written = writeOutput(targets[i], encoded[i]); !written) {
      outcome.kind = FileOutcome::Kind::output_failed;
      outcome.reason = written.error().message();
      return outcome;
    }
    outcome.written.push_back(targets[i]);
  }
  return outcome;
}

} // namespace emotionize
