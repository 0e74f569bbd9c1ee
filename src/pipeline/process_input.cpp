#include "pipeline/process_input.hpp"

#include <span>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "io/atomic_file.hpp"
#include "io/gltf_source.hpp"
#include "pipeline/interrupt.hpp"
#include "segment/segmenter.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

// What one animation of the input needs through every emotion.
struct AnimationWork {
  const Clip* clip = nullptr;
  HumanoidMapping mapping;
  Segmentation segmentation;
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
  work.segmentation = segmentClip(clip, *mapping, SegmentOptions{});
  work.mapping = std::move(mapping.value());
  return work;
}

// The variant of every animation for one emotion.
Result<std::vector<Clip>> applyToAll(const std::vector<AnimationWork>& work,
                                     const EmotionChoice& emotion, const ConvertPlan& plan) {
  std::vector<Clip> clips;
  for (const AnimationWork& animation : work) {
    Result<EmotionResult> result = applyEmotion(
        *animation.clip, animation.mapping, animation.segmentation, emotion.profile, plan.chain);
    if (!result) {
      return Error{result.error().where, "emotion '" + emotion.name + "': " + result.error().what};
    }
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

  // Everything is computed and encoded before the first write, so a failing emotion or clip
  // leaves no partial set of outputs behind.
  const GltfWriteOptions writeOptions{containerFor(input, plan), plan.body_mesh};
  std::vector<std::vector<unsigned char>> encoded;
  for (const EmotionChoice& emotion : plan.emotions) {
    Result<std::vector<Clip>> clips = applyToAll(work, emotion, plan);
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

  FileOutcome outcome;
  if (plan.dry_run) {
    outcome.written = outputs.variants;
    return outcome;
  }
  for (std::size_t e = 0; e < encoded.size(); ++e) {
    if (Status written = writeOutput(outputs.variants[e], encoded[e]); !written) {
      outcome.kind = FileOutcome::Kind::output_failed;
      outcome.reason = written.error().message();
      return outcome;
    }
    outcome.written.push_back(outputs.variants[e]);
  }
  return outcome;
}

} // namespace emotionize
