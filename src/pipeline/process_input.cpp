#include "pipeline/process_input.hpp"

#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "emotion/measure.hpp"
#include "io/atomic_file.hpp"
#include "io/bvh_writer.hpp"
#include "io/gltf_source.hpp"
#include "mapping/mapping_json.hpp"
#include "modify/constraints.hpp"
#include "pipeline/animation_names.hpp"
#include "pipeline/body_proportions.hpp"
#include "pipeline/interrupt.hpp"
#include "pipeline/report.hpp"
#include "pipeline/upright.hpp"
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

// The variant of every animation for one emotion; its report section goes into `sections`.
// names[a] is the name animation a's variant gets in `output`.
Result<std::vector<Clip>> applyToAll(const std::vector<AnimationWork>& work,
                                     const EmotionChoice& emotion, const fs::path& output,
                                     const std::vector<std::string>& names, const ConvertPlan& plan,
                                     std::vector<ReportAnimation>& sections) {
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
    section["animation"] = names[a];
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
    sections[a].emotions[emotion.name] = std::move(section);
    clips.push_back(std::move(result->clip));
  }
  return clips;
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
    orientation = turnUpright(*file, plan.up, plan.mapping);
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

  // Everything is computed and encoded before the first write, so a failing emotion or clip
  // leaves no partial set of outputs behind.
  const OutputFormat format = outputFormatFor(input, plan);
  GltfWriteOptions writeOptions;
  writeOptions.container = format == OutputFormat::gltf ? GltfContainer::gltf : GltfContainer::glb;
  writeOptions.body_mesh = plan.body_mesh;
  writeOptions.body = bodyProportions(work.front().clip->skeleton, work.front().mapping);
  const std::vector<std::string> inputNames = inputAnimationNames(*file, input);
  // --combine: the input's animations first, then every emotion's variants.
  std::vector<Clip> combined = plan.combine ? file->clips : std::vector<Clip>{};
  std::vector<std::string> combinedNames = plan.combine ? inputNames : std::vector<std::string>{};
  std::vector<std::vector<unsigned char>> encoded;
  for (std::size_t e = 0; e < plan.emotions.size(); ++e) {
    std::vector<std::string> names;
    for (std::size_t a = 0; a < work.size(); ++a) {
      names.push_back(variantAnimationName(plan.clip_name, inputNames[a], plan.emotions[e].name,
                                           static_cast<int>(a), plan.combine));
    }
    Result<std::vector<Clip>> clips = applyToAll(
        work, plan.emotions[e], outputs.variants[plan.combine ? 0 : e], names, plan, sections);
    if (!clips) {
      return inputFailed(clips.error().message());
    }
    if (plan.combine) {
      std::move(clips->begin(), clips->end(), std::back_inserter(combined));
      combinedNames.insert(combinedNames.end(), names.begin(), names.end());
      continue;
    }
    Result<std::vector<unsigned char>> bytes =
        encodeOutput(format, clips.value(), names, *file, writeOptions);
    if (!bytes) {
      return inputFailed(bytes.error().message());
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
  nlohmann::ordered_json reportJson = buildReport(
      input, mappingToJson(work.front().mapping, work.front().clip->skeleton), sections);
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
