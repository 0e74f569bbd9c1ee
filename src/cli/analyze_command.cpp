// emotionize analyze: measures the style change between neutral and emotional takes of the
// same action, prints it, and writes an emotion profile calibrated to reproduce it
// (analysis/pair_analysis.hpp, analysis/calibration.hpp).

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "build_config.hpp"

#include "analysis/pair_analysis.hpp"
#include "analysis/perceptual_change.hpp"
#include "analysis/profile_json.hpp"
#include "cli/analyze_judge.hpp"
#include "cli/commands.hpp"
#include "cli/exit_code.hpp"
#include "cli/logging.hpp"
#include "core/bounded_file.hpp"
#include "core/file_identity.hpp"
#include "emotion/profile_schema.hpp"
#include "io/atomic_file.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

struct AnalyzeOptions {
  fs::path neutral;
  fs::path emotional;
  std::vector<std::string> pair_values; // --pair N E, repeated: flattened
  fs::path pairs_file;
  std::string name = "emotion";
  std::string description;
  std::string source_note;
  fs::path output;
  fs::path leave_one_out_table;
  JudgeOptions judge;
};

Result<std::vector<PathPair>> collectPairs(const AnalyzeOptions& options) {
  std::vector<PathPair> pairs;
  if (!options.neutral.empty() || !options.emotional.empty()) {
    if (options.neutral.empty() || options.emotional.empty()) {
      return Error{"", "--neutral and --emotional go together"};
    }
    pairs.emplace_back(options.neutral, options.emotional);
  }
  for (size_t i = 0; i + 1 < options.pair_values.size(); i += 2) {
    pairs.emplace_back(options.pair_values[i], options.pair_values[i + 1]);
  }
  if (!options.pairs_file.empty()) {
    Result<FileBytes> list =
        readBoundedFile(options.pairs_file, kMaxConfigFileBytes, "a pairs list");
    if (!list) {
      return list.error();
    }
    std::istringstream in{std::string(list->text())};
    // Relative paths in a list file are relative to the list's folder.
    const fs::path base = options.pairs_file.parent_path();
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') {
        continue;
      }
      std::istringstream words(line);
      std::string neutral;
      std::string emotional;
      std::string extra;
      if (!(words >> neutral >> emotional) || (words >> extra)) {
        return Error{options.pairs_file.string() + ":" + std::to_string(number),
                     "expected two paths: NEUTRAL EMOTIONAL"};
      }
      pairs.emplace_back(base / neutral, base / emotional);
    }
  }
  if (pairs.empty()) {
    return Error{"", "no pairs to analyze: give --neutral N --emotional E, --pair N E or --pairs "
                     "LIST"};
  }
  return pairs;
}

std::string provenance(const AnalyzeOptions& options, const std::vector<PathPair>& pairs) {
  std::string clips;
  for (const auto& [neutral, emotional] : pairs) {
    clips += (clips.empty() ? "" : ", ") + neutral.filename().string() + " -> " +
             emotional.filename().string();
  }
  std::string text = "Calibrated by emotionize " + std::string(build::kVersion) + " analyze (" +
                     (options.judge.fit == "joint" ? "joint fit" : "median") + " over " +
                     std::to_string(pairs.size()) + " pairs): " + clips + ".";
  if (!options.source_note.empty()) {
    text += " " + options.source_note;
  }
  return text;
}

void printChanges(const PairAnalysis& analysis) {
  std::printf("%-16s", "change");
  for (const TakePair& pair : analysis.pairs) {
    std::printf(" %12.12s", pair.label.c_str());
  }
  std::printf(" %9s %9s\n", "min", "max");
  for (const StyleQuantity& q : styleQuantities()) {
    std::printf("%-16s", q.name.c_str());
    double low = INFINITY;
    double high = -INFINITY;
    for (const TakePair& pair : analysis.pairs) {
      const double v = q.get(pair.real);
      low = std::min(low, v);
      high = std::max(high, v);
      std::printf(" %12.3f", v);
    }
    std::printf(" %9.3f %9.3f\n", low, high);
  }
}

// The perceptual change (analysis/perceptual_change.hpp) of each pair: as measured, and scaled.
void printPerceptualChanges(const PairAnalysis& analysis) {
  std::vector<FeatureVector> changes;
  for (const TakePair& pair : analysis.pairs) {
    const PreparedClip& n = pair.neutral.prepared;
    const PreparedClip& e = pair.emotional.prepared;
    changes.push_back(perceptualChange(describeMotion(n.clip(), n.mapping()),
                                       describeMotion(e.clip(), e.mapping())));
  }
  std::printf("\n%-16s %-9s", "perceptual", "unit");
  for (const TakePair& pair : analysis.pairs) {
    std::printf(" %12.12s", pair.label.c_str());
  }
  std::printf("   (scaled: change / scale)\n");
  for (const FeatureInfo& info : featureTable()) {
    const auto f = static_cast<size_t>(info.feature);
    std::printf("%-16s %-9.9s", std::string(info.name).c_str(), std::string(info.unit).c_str());
    for (const FeatureVector& change : changes) {
      std::printf(" %12.3f", change[f]);
    }
    std::printf("  ");
    for (const FeatureVector& change : changes) {
      std::printf(" %6.2f", change[f] / featureScale(info.feature));
    }
    std::printf("\n");
  }
}

void printProfile(const PairAnalysis& analysis) {
  std::printf("\n%-34s", "parameter");
  for (const TakePair& pair : analysis.pairs) {
    std::printf(" %12.12s", pair.label.c_str());
  }
  std::printf(" %9s\n", "median");
  for (const ProfileKey& key : profileSchema()) {
    if (key.kind != KeyKind::number || !key.get(analysis.combined) ||
        key.get(analysis.combined) == key.get(EmotionProfile{})) {
      continue;
    }
    std::printf("%-34s", key.path.c_str());
    for (const CalibrationResult& fit : analysis.fits) {
      std::printf(" %12.3f", key.get(fit.profile).value_or(NAN));
    }
    std::printf(" %9.3f\n", *key.get(analysis.combined));
  }
  for (size_t i = 0; i < analysis.fits.size(); ++i) {
    const CalibrationResult& fit = analysis.fits[i];
    if (!fit.converged) {
      spdlog::warn("{}: calibration did not converge in {} iterations", analysis.pairs[i].label,
                   fit.iterations);
    }
    for (const std::string& path : fit.at_limit) {
      spdlog::warn("{}: {} is at the limit of its range", analysis.pairs[i].label, path);
    }
  }
}

void printJointFit(const PairAnalysis& analysis, const JointFitResult& joint) {
  std::printf("\njoint fit: loss %.3f -> %.3f in %d iterations (%d chain runs); scaled distance "
              "per pair:",
              joint.start_loss, joint.loss, joint.iterations, joint.evaluations);
  for (size_t i = 0; i < analysis.pairs.size(); ++i) {
    std::printf(" %s %.2f", analysis.pairs[i].label.c_str(), joint.pair_distance[i]);
  }
  std::printf("\n%-34s %9s %9s\n", "parameter", "median", "joint");
  for (const FitParameter& parameter : fitParameters()) {
    std::printf("%-34s %9.3f %9.3f\n", parameter.path.c_str(),
                parameterValue(parameter, analysis.combined),
                parameterValue(parameter, joint.profile));
  }
}

// Markdown: one row per held-out pair and quantity share, then the mean per quantity.
std::string leaveOneOutTable(const std::string& name, const std::vector<HeldOut>& rows) {
  std::string out = "| " + name + " (held out) |";
  std::string rule = "|---|";
  for (const StyleQuantity& q : styleQuantities()) {
    out += " " + q.name + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  std::vector<double> sum(styleQuantities().size(), 0.0);
  std::vector<int> count(styleQuantities().size(), 0);
  char cell[32];
  for (const HeldOut& row : rows) {
    out += "| " + row.label + " |";
    for (size_t i = 0; i < styleQuantities().size(); ++i) {
      const double share = reproducedShare(styleQuantities()[i], row.real, row.reproduced);
      if (std::isnan(share)) {
        out += " – |";
        continue;
      }
      sum[i] += share;
      ++count[i];
      std::snprintf(cell, sizeof cell, " %.0f%% |", 100.0 * share);
      out += cell;
    }
    out += "\n";
  }
  out += "| **mean** |";
  for (size_t i = 0; i < sum.size(); ++i) {
    if (count[i] == 0) {
      out += " – |";
      continue;
    }
    std::snprintf(cell, sizeof cell, " **%.0f%%** |", 100.0 * sum[i] / count[i]);
    out += cell;
  }
  return out + "\n";
}

Status writeText(const fs::path& path, const std::string& text) {
  return writeFileAtomically(path,
                             {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}

// -o and --leave-one-out replace neither a take, the pairs list, nor each other.
Status checkOutputs(const AnalyzeOptions& options, const std::vector<PathPair>& pairs) {
  ReadFiles read;
  for (const auto& [neutral, emotional] : pairs) {
    read.add(neutral, "the neutral take");
    read.add(emotional, "the emotional take");
  }
  if (!options.pairs_file.empty()) {
    read.add(options.pairs_file, "the pairs list");
  }
  return read.claimOutputs({options.output, options.leave_one_out_table},
                           "choose another output path");
}

int runAnalyze(const AnalyzeOptions& options) {
  if (!options.judge.set_file.empty()) {
    return runJudge(options.judge);
  }
  Result<std::vector<PathPair>> pairs = collectPairs(options);
  if (!pairs) {
    spdlog::error("{}", pairs.error().message());
    return kExitUsage;
  }
  if (Status free = checkOutputs(options, *pairs); !free) {
    spdlog::error("{}", free.error().message());
    return kExitUsage;
  }
  EmotionProfile base;
  base.name = options.name;
  base.description = options.description;
  base.source = provenance(options, *pairs);
  Result<PairAnalysis> analysis = analyzePairs(*pairs, base);
  if (!analysis) {
    spdlog::error("{}", analysis.error().message());
    return kExitInputFailed;
  }
  printChanges(*analysis);
  printPerceptualChanges(*analysis);
  printProfile(*analysis);
  EmotionProfile fitted = analysis->combined;
  if (options.judge.fit == "joint") {
    Result<JointFitResult> joint = fitPairsJointly(*analysis);
    if (!joint) {
      spdlog::error("{}", joint.error().message());
      return kExitInputFailed;
    }
    printJointFit(*analysis, *joint);
    fitted = joint->profile;
  }
  if (!options.leave_one_out_table.empty()) {
    Result<std::vector<HeldOut>> rows = leaveOneOut(*analysis, base);
    if (!rows) {
      spdlog::error("{}", rows.error().message());
      return kExitUsage;
    }
    const std::string table = leaveOneOutTable(options.name, *rows);
    std::printf("\nleave one out: share of the real change reproduced\n%s", table.c_str());
    if (Status written = writeText(options.leave_one_out_table, table); !written) {
      spdlog::error("{}", written.error().message());
      return kExitOutputFailed;
    }
  }
  if (!options.output.empty()) {
    if (Status written = writeText(options.output, formatProfile(fitted)); !written) {
      spdlog::error("{}", written.error().message());
      return kExitOutputFailed;
    }
    spdlog::info("wrote {}", options.output.string());
  }
  return kExitSuccess;
}

} // namespace

Subcommand addAnalyzeCommand(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "Measure neutral -> emotional takes of one action and write a calibrated profile");
  sub->add_option("--neutral", options->neutral, "the neutral take");
  sub->add_option("--emotional", options->emotional, "the emotional take of the same action");
  sub->add_option("--pair", options->pair_values, "NEUTRAL EMOTIONAL (repeatable)")
      ->expected(2)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--pairs", options->pairs_file,
                  "list file: one 'NEUTRAL EMOTIONAL' pair per line (paths relative to it)");
  sub->add_option("--name", options->name, "the profile's name (as used by --emotion)");
  sub->add_option("--description", options->description, "one line for --list-emotions");
  sub->add_option("--source-note", options->source_note,
                  "appended to the profile's source: the data's license and citation");
  sub->add_option("-o,--output", options->output, "write the calibrated profile (JSON)");
  sub->add_option("--leave-one-out", options->leave_one_out_table,
                  "also convert each pair's neutral take with the profile of the other pairs and "
                  "write the share of the real change it reproduces (Markdown table)");
  sub->add_option("--judge-set", options->judge.set_file,
                  "judge a calibration set instead: list file of 'EMOTION NEUTRAL EMOTIONAL' "
                  "lines; runs leave-one-content-out");
  sub->add_option("--fit", options->judge.fit,
                  "how each emotion is calibrated: median (of per-pair fits) or joint (the median "
                  "refined by a fit over all pairs; the default)")
      ->check(CLI::IsMember({"median", "joint"}));
  sub->add_option("--judge-table", options->judge.table,
                  "with --judge-set: write the judged variants (Markdown)");
  sub->add_option("--changes-csv", options->judge.changes_csv,
                  "with --judge-set: write the real perceptual changes (CSV)");
  sub->add_option("--judge-profiles", options->judge.judge_profiles,
                  "with --judge-set: also judge these profiles (names or files) on the set")
      ->delimiter(',');
  sub->add_flag("--no-loco", options->judge.skip_loco,
                "with --judge-set: skip leave-one-content-out");
  return {sub, [options]() {
            setupLogging(LogFormat::text, Verbosity::normal);
            return runAnalyze(*options);
          }};
}

} // namespace emotionize
