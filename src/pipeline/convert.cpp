#include "pipeline/convert.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <system_error>

#include <spdlog/spdlog.h>

#include "emotion/library.hpp"
#include "mapping/character_file.hpp"
#include "pipeline/animation_names.hpp"
#include "pipeline/batch.hpp"
#include "pipeline/convert_plan.hpp"
#include "pipeline/input_list.hpp"
#include "pipeline/output_names.hpp"
#include "pipeline/process_input.hpp"
#include "pipeline/shard.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

Result<Domain> parseDomain(const std::string& name, const std::string& flag) {
  std::string names;
  for (const Domain domain : kAllDomains) {
    if (name == domainName(domain)) {
      return domain;
    }
    names += (names.empty() ? "" : ", ") + std::string(domainName(domain));
  }
  return Error{flag, "unknown modifier '" + name + "' (expected one of " + names + ")"};
}

Status chooseDomains(const ConvertOptions& options, ChainOptions& chain) {
  if (!options.only.empty()) {
    chain.domains.clear();
    for (const std::string& name : options.only) {
      Result<Domain> domain = parseDomain(name, "--only");
      if (!domain) {
        return domain.error();
      }
      chain.domains.insert(*domain);
    }
  }
  for (const std::string& name : options.skip) {
    Result<Domain> domain = parseDomain(name, "--skip");
    if (!domain) {
      return domain.error();
    }
    chain.domains.erase(*domain);
  }
  return {};
}

Status chooseEmotions(const ConvertOptions& options, std::vector<EmotionChoice>& emotions) {
  std::vector<std::string> names = options.emotions;
  if (names.empty()) {
    for (const ShippedEmotion& shipped : listShippedEmotions()) {
      if (shipped.name != "neutral") {
        names.push_back(shipped.name);
      }
    }
    if (names.empty()) {
      return Error{shippedEmotionsDir().string(), "no shipped emotion profiles found"};
    }
  }
  for (const std::string& name : names) {
    Result<EmotionProfile> profile = loadEmotion(name);
    if (!profile) {
      return profile.error();
    }
    // A profile given by path is named after its file, so outputs say which file made them.
    const bool isPath =
        name.find('/') != std::string::npos || fs::path(name).extension() == ".json";
    emotions.push_back(
        {isPath ? fs::path(name).stem().string() : name, std::move(profile.value())});
  }
  return {};
}

Status checkScalars(const ConvertOptions& options, ConvertPlan& plan) {
  if (!std::isfinite(options.intensity) || options.intensity < 0.0 || options.intensity > 2.0) {
    return Error{"--intensity",
                 "expected a number in [0, 2], got " + std::to_string(options.intensity)};
  }
  plan.chain.intensity = options.intensity;
  plan.chain.keep_path = options.keep_path;
  if (options.jobs < 0) {
    return Error{"--jobs", "expected a positive number of jobs (or 0 for one per core), got " +
                               std::to_string(options.jobs)};
  }
  if (options.bvh_scale && (!std::isfinite(*options.bvh_scale) || *options.bvh_scale <= 0.0)) {
    return Error{"--bvh-scale", "expected a positive scale to metres (0.01 for centimetres)"};
  }
  plan.read.bvh.scale_to_metres = options.bvh_scale;
  if (options.format == "glb") {
    plan.format = OutputFormat::glb;
  } else if (options.format == "gltf") {
    plan.format = OutputFormat::gltf;
  } else if (options.format == "bvh") {
    plan.format = OutputFormat::bvh;
  } else if (!options.format.empty()) {
    return Error{"--format", "expected glb, gltf or bvh, got '" + options.format + "'"};
  }
  if (options.up == "auto") {
    plan.up = UpAxis::detect;
  } else if (options.up == "y") {
    plan.up = UpAxis::y;
  } else if (options.up == "z") {
    plan.up = UpAxis::z;
  } else {
    return Error{"--up", "expected auto, y or z, got '" + options.up + "'"};
  }
  if (options.combine && plan.format == OutputFormat::bvh) {
    return Error{"--combine", "a BVH file holds one animation; --combine needs --format glb or "
                              "gltf"};
  }
  if (options.combine && options.name_pattern != kDefaultNamePattern) {
    return Error{"--combine", "--combine names its file {stem}.emotions.{ext}; leave out "
                              "--name-pattern"};
  }
  if (!options.clip_name.empty()) {
    if (Status checked = checkClipNamePattern(options.clip_name); !checked) {
      return checked.error();
    }
  }
  plan.clip_name = options.clip_name;
  plan.combine = options.combine;
  plan.body_mesh = options.body_mesh;
  plan.constraints = options.constraints;
  plan.quality_errors = options.quality_errors;
  plan.dry_run = options.dry_run;
  plan.preview = options.preview;
  plan.preview_clip = options.preview_clip;
  return checkNamePattern(options.name_pattern);
}

Status readCharacter(const ConvertOptions& options, ConvertPlan& plan) {
  Result<CharacterFile> character = readCharacterAndMap(options.character_file, options.map_file);
  if (!character) {
    return character.error();
  }
  plan.character = std::move(character.value());
  return {};
}

Result<ConvertPlan> planConvert(const ConvertOptions& options) {
  ConvertPlan plan;
  for (Status step : {checkScalars(options, plan), chooseDomains(options, plan.chain),
                      chooseEmotions(options, plan.emotions), readCharacter(options, plan)}) {
    if (!step) {
      return step.error();
    }
  }
  return plan;
}

// Every file besides the inputs that the run reads: no output may replace one.
ReadFiles configurationFiles(const ConvertOptions& options, const ConvertPlan& plan,
                             const InputList& inputs) {
  ReadFiles read;
  for (const EmotionChoice& emotion : plan.emotions) {
    if (!emotion.profile.file.empty()) {
      read.add(emotion.profile.file, "the emotion profile");
    }
  }
  if (!options.map_file.empty()) {
    read.add(options.map_file, "the mapping file");
  }
  if (!options.character_file.empty()) {
    read.add(options.character_file, "the character file");
  }
  for (const fs::path& list : inputs.lists) {
    read.add(list, "the input list");
  }
  return read;
}

} // namespace

ConvertOutcome runConvert(const ConvertOptions& options, std::istream& standardInput,
                          ProgressStyle progress) {
  ConvertOutcome outcome;
  Result<ConvertPlan> plan = planConvert(options);
  if (!plan) {
    outcome.usage_error = plan.error();
    return outcome;
  }
  Shard shard;
  if (!options.shard.empty()) {
    Result<Shard> parsed = parseShard(options.shard);
    if (!parsed) {
      outcome.usage_error = parsed.error();
      return outcome;
    }
    shard = *parsed;
  }
  Result<InputList> inputs = collectInputs(options.inputs, standardInput);
  if (!inputs) {
    outcome.usage_error = inputs.error();
    return outcome;
  }

  // Names are planned for the whole batch, not only this shard, so two shards never write
  // the same file and every collision is caught by every shard.
  std::vector<std::string> emotionNames;
  for (const EmotionChoice& emotion : plan->emotions) {
    emotionNames.push_back(emotion.name);
  }
  const OutputNaming naming{options.name_pattern, options.out_dir, options.combine};
  std::vector<OutputPaths> outputs;
  for (const fs::path& input : inputs->files) {
    outputs.push_back(
        outputPathsFor(input, emotionNames, extensionOf(outputFormatFor(input, *plan)), naming));
  }
  if (Status checked =
          checkOutputPlan(inputs->files, outputs, configurationFiles(options, *plan, *inputs));
      !checked) {
    outcome.usage_error = checked.error();
    return outcome;
  }
  if (!options.out_dir.empty() && !options.dry_run) {
    std::error_code error;
    fs::create_directories(options.out_dir, error);
    if (error) {
      outcome.usage_error =
          Error{options.out_dir, "cannot create the output folder: " + error.message()};
      return outcome;
    }
  }

  std::vector<fs::path> selected;
  std::vector<OutputPaths> selectedOutputs;
  std::vector<SkippedInput> skipped;
  for (std::size_t i = 0; i < inputs->files.size(); ++i) {
    if (shard.holds(i)) {
      selected.push_back(inputs->files[i]);
      selectedOutputs.push_back(outputs[i]);
    }
  }
  for (const SkippedInput& skip : inputs->skipped) {
    if (std::find(selected.begin(), selected.end(), skip.path) != selected.end()) {
      skipped.push_back(skip);
    }
  }
  if (shard.count > 1) {
    spdlog::info("shard {}/{}: {} of {} input files", shard.index, shard.count, selected.size(),
                 inputs->files.size());
  }

  ProgressReporter reporter(progress);
  const ConvertPlan& fixedPlan = plan.value();
  const BatchResult result = runBatch(
      selected, options.jobs,
      [&](std::size_t index, const fs::path& input) {
        return processInput(input, selectedOutputs[index], fixedPlan);
      },
      reporter);
  logSummary(selected, result, skipped, options.dry_run);
  outcome.summary = summarize(result, skipped);
  return outcome;
}

} // namespace emotionize
