#pragma once
// emotionize analyze --judge-set LIST: the judge and leave-one-content-out over a calibration
// set (analysis/content_loco.hpp). LIST holds one "EMOTION NEUTRAL EMOTIONAL" triple per line
// (paths relative to the list, # comments); the neutral file's stem names the content.

#include <filesystem>
#include <string>
#include <vector>

namespace emotionize {

struct JudgeOptions {
  std::filesystem::path set_file;
  std::string fit = "joint";               // median | joint
  std::filesystem::path table;             // Markdown: leave-one-content-out (+ profiles judged)
  std::filesystem::path changes_csv;       // the real changes, unscaled, one row per pair
  std::vector<std::string> judge_profiles; // names or paths, judged on the whole set
  bool skip_loco = false;
};

// The exit code (cli/exit_code.hpp).
int runJudge(const JudgeOptions& options);

} // namespace emotionize
