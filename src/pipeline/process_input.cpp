#include "pipeline/process_input.hpp"

#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "emotion/measure.hpp"
#include "io/atomic_file.hpp"
#include "io/gltf_source.hpp"
#include "mapping/mapping_json.hpp"
#include "modify/constraints.hpp"
#include "pipeline/interrupt.hpp"
#include "pipeline/preview_output.hpp"
#include "pipeline/report.hpp"
#include "preview/measured_change.hpp"
#include "segment/segmenter.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

// What one animation of the input needs through every emotion.
struct AnimationWork {
  const Clip* clip = nullptr;
  HumanoidMapping mapping;
  Segmentation segmentation;
  // Measured once for every emotion; empty for a clip that fails validation, which
  // applyEmotion then reports.
  std::optional<ClipMeasurements> measured;
  const AnimationSettings* settings = nullptr; // from the character file, may be null
};

FileOutcome inputFailed(std::string reason) {
  return {FileOutcome::Kind::input_failed, std::move(reason), {}};
}

const AnimationSettings* settingsFor(const std::string& clipName, const ConvertPlan& plan) {
  auto it = plan.animations.find(clipName);
  if (it == plan.animations.end()) {
    it = plan.animations.find("*");
  }
  return it == plan.animations.end() ? nullptr : &it->second;
}

Status writeOutput(const fs::path& path, std::span<const unsigned char> bytes) {
  const auto ticket = beginWrite();
  if (!ticket) {
    return Error{path.string(), "not written: the run was interrupted"};
  }
  return writeFileAtomically(path, bytes);
}

Result<AnimationWork> prepareAnimation(const Clip& clip, const fs::path& input,
                                       const ConvertPlan& plan) {
  Result<HumanoidMapping> mapping = mapHumanoid(clip, plan.mapping);
  if (!mapping) {
    return mapping.error();
  }
  for (const std::string& warning : mapping->warnings) {
    spdlog::warn("{}: {}: {}", input.string(), clip.name, warning);
  }
  AnimationWork work;
  work.clip = &clip;
  work.settings = settingsFor(clip.name, plan);
  SegmentOptions segmentOptions;
  if (work.settings != nullptr) {
    segmentOptions.main_effector = work.settings->main_effector;
    segmentOptions.boundaries_s = work.settings->period_boundaries_s;
  }
  work.segmentation = segmentClip(clip, *mapping, segmentOptions);
  if (!clip.validate()) {
    work.measured = measureClip(clip, *mapping, work.segmentation);
  }
  work.mapping = std::move(mapping.value());
  return work;
}

// The variant of every animation for one emotion; its report section goes into `sections`, and
// the animation `previewed` (when set) into `previews`.
Result<std::vector<Clip>>
applyToAll(const std::vector<AnimationWork>& work, const EmotionChoice& emotion,
           const fs::path& output, const ConvertPlan& plan, std::vector<ReportAnimation>& sections,
           std::optional<std::size_t> previewed, std::vector<PreviewVariant>& previews) {
  std::vector<Clip> clips;
  for (std::size_t a = 0; a < work.size(); ++a) {
    const AnimationWork& animation = work[a];
    Result<EmotionResult> result =
        animation.measured
            ? applyEmotion(*animation.clip, animation.mapping, animation.segmentation,
                           emotion.profile, plan.chain, *animation.measured)
            : applyEmotion(*animation.clip, animation.mapping, animation.segmentation,
                           emotion.profile, plan.chain);
    if (!result) {
      return Error{result.error().where, "emotion '" + emotion.name + "': " + result.error().what};
    }
    nlohmann::ordered_json section;
    section["output"] = output.filename().string(); // beside the report, so it can move
    for (const auto& [key, value] : result->report.items()) {
      section[key] = value;
    }
    if (plan.constraints) {
      static const std::vector<EffectorTarget> kNoTargets;
      const auto& targets =
          work[a].settings != nullptr ? work[a].settings->effector_targets : kNoTargets;
      section["constraints"] = applyConstraints(result->clip, *work[a].clip, result->warp,
                                                work[a].mapping, work[a].segmentation, targets)
                                   .report;
    }
    if (previewed == a) {
      previews.push_back({emotion.name,
                          result->clip,
                          std::move(result->warp),
                          measuredChangeFrom(section["measured"]),
                          {}});
    }
    sections[a].emotions[emotion.name] = std::move(section);
    clips.push_back(std::move(result->clip));
  }
  return clips;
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

  std::vector<AnimationWork> work;
  for (const Clip& clip : file->clips) {
    Result<AnimationWork> prepared = prepareAnimation(clip, input, plan);
    if (!prepared) {
      return inputFailed(prepared.error().message());
    }
    work.push_back(std::move(prepared.value()));
  }
  std::vector<ReportAnimation> sections;
  for (const AnimationWork& animation : work) {
    sections.push_back({animation.clip, &animation.segmentation});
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

  // Everything is computed and encoded before the first write, so a failing emotion or clip
  // leaves no partial set of outputs behind.
  const GltfWriteOptions writeOptions{containerFor(input, plan), plan.body_mesh};
  std::vector<std::vector<unsigned char>> encoded;
  for (std::size_t e = 0; e < plan.emotions.size(); ++e) {
    Result<std::vector<Clip>> clips = applyToAll(work, plan.emotions[e], outputs.variants[e], plan,
                                                 sections, previewed, previews);
    if (!clips) {
      return inputFailed(clips.error().message());
    }
    Result<std::vector<unsigned char>> bytes =
        encodeGltf(clips.value(), file->gltf.get(), writeOptions);
    if (!bytes) {
      return inputFailed(bytes.error().message());
    }
    if (previewed) {
      previews.back().gltf = bytes.value();
    }
    encoded.push_back(std::move(bytes.value()));
  }
  const std::string report = formatReport(buildReport(
      input, mappingToJson(work.front().mapping, work.front().clip->skeleton), sections));

  std::vector<fs::path> targets = outputs.variants;
  targets.push_back(outputs.report);
  const auto* reportBytes = reinterpret_cast<const unsigned char*>(report.data());
  encoded.emplace_back(reportBytes, reportBytes + report.size());
  std::optional<Error> previewRefused;
  if (previewed) {
    const AnimationWork& shown = work[*previewed];
    Result<EncodedPreview> preview =
        encodePreview(input, outputs.report, {*shown.clip, shown.mapping, shown.segmentation},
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
