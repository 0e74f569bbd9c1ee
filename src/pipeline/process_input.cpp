#include "pipeline/process_input.hpp"

#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "core/file_identity.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/atomic_file.hpp"
#include "io/bvh_writer.hpp"
#include "io/gltf_source.hpp"
#include "mapping/mapping_json.hpp"
#include "modify/constraints.hpp"
#include "modify/dense_clip.hpp"
#include "pipeline/animation_names.hpp"
#include "pipeline/body_proportions.hpp"
#include "pipeline/interrupt.hpp"
#include "pipeline/preview_output.hpp"
#include "pipeline/report.hpp"
#include "pipeline/report_json.hpp"
#include "pipeline/upright.hpp"
#include "preview/measured_change.hpp"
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

// The variant of every animation for one emotion; its report entries go into `sections`, and
// the animation `previewed` (when set) into `previews`. names[a] is the name animation a's
// variant gets in `output`.
Result<std::vector<Clip>> applyToAll(const std::vector<AnimationWork>& work,
                                     const EmotionChoice& emotion, const fs::path& output,
                                     const std::vector<std::string>& names, const ConvertPlan& plan,
                                     std::vector<ReportAnimation>& sections,
                                     std::optional<std::size_t> previewed,
                                     std::vector<PreviewVariant>& previews) {
  std::vector<Clip> clips;
  for (std::size_t a = 0; a < work.size(); ++a) {
    const PreparedClip& prepared = work[a].prepared;
    ChainOptions chain = plan.chain;
    chain.keep_path = chain.keep_path || work[a].settings.keep_path.value_or(false);
    Result<EmotionResult> result = applyEmotion(prepared, emotion.profile, chain);
    if (!result) {
      return Error{result.error().where, "emotion '" + emotion.name + "': " + result.error().what};
    }
    // The output's name alone: it lies beside the report, so both can move.
    ReportEmotion entry{
        emotion.name, output.filename().string(), names[a], std::move(result->summary), {}, {}};
    if (plan.constraints) {
      entry.constraints = applyConstraints(result->clip, prepared.clip(), result->warp,
                                           prepared.mapping(), prepared.segmentation(),
                                           work[a].settings.effector_targets, result->stride);
    }
    Result<MotionQuality> quality = checkQuality(
        *result, prepared, output.string() + ": " + prepared.clip().name, plan.quality_errors);
    if (!quality) {
      return quality.error();
    }
    entry.quality = std::move(quality.value());
    entry.perceptual = perceptualChange(describeMotion(prepared.clip(), prepared.mapping()),
                                        describeMotion(result->clip, prepared.mapping()));
    if (previewed == a) {
      previews.push_back({emotion.name,
                          result->clip,
                          result->warp,
                          measuredChangeFrom(measuredToJson(entry.summary.measured_before,
                                                            entry.summary.measured_after)),
                          {}});
    }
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

// {name} of every animation of the file (pipeline/animation_names.hpp).
std::vector<std::string> inputAnimationNames(const MotionFile& file, const fs::path& input) {
  std::vector<std::string> names;
  const auto count = static_cast<int>(file.clips.size());
  for (int a = 0; a < count; ++a) {
    const std::string own =
        static_cast<std::size_t>(a) < file.clip_names.size() ? file.clip_names[a] : "";
    names.push_back(inputAnimationName(own, input.stem().string(), a, count));
  }
  return names;
}

// One output file of `clips`, whose animations are called `names`.
Result<std::vector<unsigned char>> encodeOutput(OutputFormat format, const std::vector<Clip>& clips,
                                                const std::vector<std::string>& names,
                                                const MotionFile& file, GltfWriteOptions options) {
  if (format == OutputFormat::bvh) {
    if (clips.size() != 1) {
      return Error{file.path.string(), "a BVH file holds one animation, this input has " +
                                           std::to_string(clips.size()) +
                                           "; write glTF (--format glb) instead"};
    }
    return encodeBvh(clips.front(), file.bvh.get());
  }
  options.animation_names = names;
  return encodeGltf(clips, file.gltf.get(), options);
}

} // namespace

FileOutcome processInput(const fs::path& input, const OutputPaths& outputs,
                         const ConvertPlan& plan) {
  Result<MotionFile> file = readMotionFile(input, plan.read);
  if (!file) {
    return inputFailed(file.error().message());
  }
  std::optional<nlohmann::ordered_json> orientation;
  if (!file->up_axis_declared) {
    orientation = turnUpright(*file, plan.up, plan.character.mapping);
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

  std::optional<std::size_t> previewed;
  if (plan.preview) {
    Result<std::size_t> chosen = choosePreviewAnimation(input, file->clips, plan.preview_clip);
    if (!chosen) {
      return inputFailed(chosen.error().message());
    }
    previewed = *chosen;
  }
  std::vector<PreviewVariant> previews;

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
  const OutputFormat format = outputFormatFor(input, plan);
  GltfWriteOptions writeOptions;
  writeOptions.container = format == OutputFormat::gltf ? GltfContainer::gltf : GltfContainer::glb;
  writeOptions.body_mesh = plan.body_mesh;
  writeOptions.body =
      bodyProportions(work.front().prepared.clip().skeleton, work.front().prepared.mapping());
  const std::vector<std::string> inputNames = inputAnimationNames(*file, input);
  // --combine: the input's animations first, then every emotion's variants.
  std::vector<Clip> combined;
  if (plan.combine) {
    for (const AnimationWork& animation : work) {
      combined.push_back(animation.prepared.clip());
    }
  }
  std::vector<std::string> combinedNames = plan.combine ? inputNames : std::vector<std::string>{};
  std::vector<std::vector<unsigned char>> encoded;
  for (std::size_t e = 0; e < plan.emotions.size(); ++e) {
    std::vector<std::string> names;
    for (std::size_t a = 0; a < work.size(); ++a) {
      names.push_back(variantAnimationName(plan.clip_name, inputNames[a], plan.emotions[e].name,
                                           static_cast<int>(a), plan.combine));
    }
    Result<std::vector<Clip>> clips =
        applyToAll(work, plan.emotions[e], outputs.variants[plan.combine ? 0 : e], names, plan,
                   sections, previewed, previews);
    if (!clips) {
      return inputFailed(clips.error().message());
    }
    const bool ownFile = !plan.combine;
    if (previewed && (!ownFile || format == OutputFormat::bvh)) {
      // The player plays glTF: a variant that gets no glTF file of its own is encoded for it.
      GltfWriteOptions shown = writeOptions;
      shown.container = GltfContainer::glb;
      Result<std::vector<unsigned char>> bytes =
          encodeOutput(OutputFormat::glb, clips.value(), names, *file, shown);
      if (!bytes) {
        return inputFailed(bytes.error().message());
      }
      previews.back().gltf = std::move(bytes.value());
    }
    if (!ownFile) {
      std::move(clips->begin(), clips->end(), std::back_inserter(combined));
      combinedNames.insert(combinedNames.end(), names.begin(), names.end());
      continue;
    }
    Result<std::vector<unsigned char>> bytes =
        encodeOutput(format, clips.value(), names, *file, writeOptions);
    if (!bytes) {
      return inputFailed(bytes.error().message());
    }
    if (previewed && format != OutputFormat::bvh) {
      previews.back().gltf = bytes.value();
    }
    encoded.push_back(std::move(bytes.value()));
  }
  if (plan.combine) {
    Result<std::vector<unsigned char>> bytes =
        encodeOutput(format, combined, combinedNames, *file, writeOptions);
    if (!bytes) {
      return inputFailed(bytes.error().message());
    }
    encoded.push_back(std::move(bytes.value()));
  }
  const PreparedClip& first = work.front().prepared;
  nlohmann::ordered_json reportJson =
      buildReport(input, mappingToJson(first.mapping(), first.clip().skeleton), sections);
  if (orientation) {
    reportJson["input"]["orientation"] = *orientation;
  }
  if (plan.combine) {
    for (std::size_t a = 0; a < work.size(); ++a) {
      reportJson["animations"][a]["original"] = {
          {"output", outputs.variants[0].filename().string()}, {"animation", inputNames[a]}};
    }
  }
  const std::string report = formatReport(reportJson);

  std::vector<fs::path> targets = outputs.variants;
  targets.push_back(outputs.report);
  const auto* reportBytes = reinterpret_cast<const unsigned char*>(report.data());
  encoded.emplace_back(reportBytes, reportBytes + report.size());
  std::optional<Error> previewRefused;
  if (previewed) {
    const AnimationWork& shown = work[*previewed];
    Result<EncodedPreview> preview = encodePreview(
        input, outputs.report,
        {shown.prepared.clip(), shown.prepared.mapping(), shown.prepared.segmentation()},
        file->gltf.get(), writeOptions, std::move(previews));
    if (!preview) {
      return inputFailed(preview.error().message());
    }
    targets.insert(targets.end(), preview->paths.begin(), preview->paths.end());
    std::move(preview->files.begin(), preview->files.end(), std::back_inserter(encoded));
    previewRefused = preview->refused;
  }

  FileOutcome outcome;
  if (plan.dry_run) {
    outcome.written = targets;
    return outcome;
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (Status written = writeOutput(targets[i], encoded[i]); !written) {
      outcome.kind = FileOutcome::Kind::output_failed;
      outcome.reason = written.error().message();
      return outcome;
    }
    outcome.written.push_back(targets[i]);
  }
  if (previewRefused) {
    outcome.kind = FileOutcome::Kind::output_failed;
    outcome.reason = previewRefused->message();
  }
  return outcome;
}

} // namespace emotionize
