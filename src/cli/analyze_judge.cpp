#include "cli/analyze_judge.hpp"

#include <cstdio>
#include <sstream>

#include <spdlog/spdlog.h>

#include "analysis/content_loco.hpp"
#include "cli/exit_code.hpp"
#include "core/bounded_file.hpp"
#include "core/file_identity.hpp"
#include "emotion/library.hpp"
#include "io/atomic_file.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

Result<std::vector<CalibrationEntry>> readSet(const fs::path& file) {
  Result<FileBytes> list = readBoundedFile(file, kMaxConfigFileBytes, "a calibration set list");
  if (!list) {
    return list.error();
  }
  std::istringstream in{std::string(list->text())};
  const fs::path base = file.parent_path();
  std::vector<CalibrationEntry> entries;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') {
      continue;
    }
    std::istringstream words(line);
    std::string emotion;
    std::string neutral;
    std::string emotional;
    std::string extra;
    if (!(words >> emotion >> neutral >> emotional) || (words >> extra)) {
      return Error{file.string() + ":" + std::to_string(number),
                   "expected three fields: EMOTION NEUTRAL EMOTIONAL"};
    }
    entries.push_back({emotion, base / neutral, base / emotional});
  }
  if (entries.empty()) {
    return Error{file.string(), "lists no pairs"};
  }
  return entries;
}

std::string changesCsv(const std::vector<CalibrationPair>& set) {
  std::string out = "emotion,content";
  for (const FeatureInfo& info : featureTable()) {
    out += "," + std::string(info.name);
  }
  out += "\n";
  char cell[32];
  for (const CalibrationPair& pair : set) {
    out += pair.emotion + "," + pair.content;
    for (const double v : pair.real_change) {
      std::snprintf(cell, sizeof cell, ",%.6g", v);
      out += cell;
    }
    out += "\n";
  }
  return out;
}

// The table and the CSV replace neither a take, the list, nor each other.
Status checkOutputs(const JudgeOptions& options, const std::vector<CalibrationEntry>& entries) {
  ReadFiles read;
  read.add(options.set_file, "the calibration set list");
  for (const CalibrationEntry& entry : entries) {
    read.add(entry.neutral, "a neutral take");
    read.add(entry.emotional, "an emotional take");
  }
  return read.claimOutputs({options.table, options.changes_csv}, "choose another output path");
}

Status writeText(const fs::path& path, const std::string& text) {
  return writeFileAtomically(path,
                             {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}

} // namespace

int runJudge(const JudgeOptions& options) {
  if (options.fit != "median" && options.fit != "joint") {
    spdlog::error("--fit: expected median or joint, got '{}'", options.fit);
    return kExitUsage;
  }
  Result<std::vector<CalibrationEntry>> entries = readSet(options.set_file);
  if (!entries) {
    spdlog::error("{}", entries.error().message());
    return kExitUsage;
  }
  if (Status free = checkOutputs(options, *entries); !free) {
    spdlog::error("{}", free.error().message());
    return kExitUsage;
  }
  std::vector<EmotionProfile> profiles;
  for (const std::string& name : options.judge_profiles) {
    Result<EmotionProfile> profile = loadEmotion(name);
    if (!profile) {
      spdlog::error("{}", profile.error().message());
      return kExitUsage;
    }
    profiles.push_back(std::move(profile.value()));
  }
  Result<std::vector<CalibrationPair>> set = loadCalibrationSet(*entries);
  if (!set) {
    spdlog::error("{}", set.error().message());
    return kExitInputFailed;
  }
  std::string table;
  if (!profiles.empty()) {
    Result<std::vector<JudgedVariant>> judged = judgeProfiles(*set, profiles);
    if (!judged) {
      spdlog::error("{}", judged.error().message());
      return kExitInputFailed;
    }
    table += "Profiles judged on the set they were calibrated on (judge of every content):\n\n" +
             judgeTable(*judged) + "\n";
  }
  if (!options.skip_loco) {
    const FitMethod method = options.fit == "joint" ? FitMethod::joint : FitMethod::median;
    Result<std::vector<JudgedVariant>> loco = leaveOneContentOut(*set, method);
    if (!loco) {
      spdlog::error("{}", loco.error().message());
      return kExitInputFailed;
    }
    table += "Leave one content out (" + options.fit + " fit; judge of the other contents):\n\n" +
             judgeTable(*loco);
  }
  std::printf("%s", table.c_str());
  for (const auto& [path, text] :
       {std::pair{options.table, table}, std::pair{options.changes_csv, changesCsv(*set)}}) {
    if (path.empty()) {
      continue;
    }
    if (Status written = writeText(path, text); !written) {
      spdlog::error("{}", written.error().message());
      return kExitOutputFailed;
    }
  }
  return kExitSuccess;
}

} // namespace emotionize
