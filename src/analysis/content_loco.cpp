#include "analysis/content_loco.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace emotionize {
namespace {

std::vector<std::string> distinct(const std::vector<CalibrationPair>& set,
                                  std::string CalibrationPair::*field) {
  std::vector<std::string> out;
  for (const CalibrationPair& pair : set) {
    if (std::find(out.begin(), out.end(), pair.*field) == out.end()) {
      out.push_back(pair.*field);
    }
  }
  return out;
}

JudgedVariant judged(const Judge& judge, const CalibrationPair& pair, FeatureVector generated) {
  JudgedVariant v{pair.content,
                  pair.emotion,
                  generated,
                  judge.label(generated, true),
                  judge.label(generated, false),
                  judge.strength(generated, pair.emotion),
                  judge.strength(scaleChange(pair.real_change), pair.emotion)};
  return v;
}

FitPair fitPairOf(const CalibrationPair& pair) {
  return {&pair.takes.neutral, pair.neutral_features, scaleChange(pair.real_change)};
}

} // namespace

Result<std::vector<CalibrationPair>>
loadCalibrationSet(const std::vector<CalibrationEntry>& entries) {
  std::vector<CalibrationPair> set;
  set.reserve(entries.size());
  for (const CalibrationEntry& entry : entries) {
    Result<Take> neutral = loadTake(entry.neutral, std::nullopt);
    if (!neutral) {
      return neutral.error();
    }
    Result<Take> emotional =
        loadTake(entry.emotional, neutral->measures.segmentation.main_effector);
    if (!emotional) {
      return emotional.error();
    }
    const std::string content = entry.neutral.stem().string();
    FeatureVector neutralFeatures =
        describeMotion(neutral->prepared.clip(), neutral->prepared.mapping());
    const FeatureVector realChange = perceptualChange(
        neutralFeatures, describeMotion(emotional->prepared.clip(), emotional->prepared.mapping()));
    TakePair takes{content, std::move(neutral.value()), std::move(emotional.value()), {}};
    takes.real = measureStyleChange(takes.neutral.measures, takes.emotional.measures);
    Result<CalibrationResult> fit = calibrateProfile(takes.neutral, takes.real, EmotionProfile{});
    if (!fit) {
      return Error{entry.neutral.string(), fit.error().message()};
    }
    set.push_back({entry.emotion, content, std::move(takes), neutralFeatures, realChange,
                   std::move(fit.value())});
  }
  return set;
}

Judge judgeOf(const std::vector<CalibrationPair>& set, const std::string& leftOut) {
  std::vector<LabelledChange> changes;
  for (const CalibrationPair& pair : set) {
    if (pair.content != leftOut) {
      changes.push_back({pair.emotion, scaleChange(pair.real_change)});
    }
  }
  return Judge::fromChanges(changes);
}

Result<EmotionProfile> fitEmotion(const std::vector<CalibrationPair>& set,
                                  const std::string& emotion, const std::string& leftOut,
                                  FitMethod method, const EmotionProfile& base,
                                  const JointFitOptions& options) {
  std::vector<EmotionProfile> singles;
  std::vector<FitPair> pairs;
  for (const CalibrationPair& pair : set) {
    if (pair.emotion == emotion && pair.content != leftOut) {
      singles.push_back(pair.single_fit.profile);
      pairs.push_back(fitPairOf(pair));
    }
  }
  if (pairs.empty()) {
    return Error{emotion, "no calibration pairs for this emotion"};
  }
  const EmotionProfile median = medianProfile(singles, base);
  if (method == FitMethod::median) {
    return median;
  }
  Result<JointFitResult> fit = fitJointly(pairs, median, fitParameters(), options);
  if (!fit) {
    return fit.error();
  }
  return fit->profile;
}

Result<std::vector<JudgedVariant>> leaveOneContentOut(const std::vector<CalibrationPair>& set,
                                                      FitMethod method,
                                                      const JointFitOptions& options) {
  std::vector<JudgedVariant> out;
  for (const std::string& content : distinct(set, &CalibrationPair::content)) {
    const Judge judge = judgeOf(set, content);
    for (const CalibrationPair& pair : set) {
      if (pair.content != content) {
        continue;
      }
      EmotionProfile base;
      base.name = pair.emotion;
      Result<EmotionProfile> profile =
          fitEmotion(set, pair.emotion, content, method, base, options);
      if (!profile) {
        return profile.error();
      }
      Result<FeatureVector> generated = generatedChange(fitPairOf(pair), *profile);
      if (!generated) {
        return generated.error();
      }
      out.push_back(judged(judge, pair, *generated));
    }
  }
  return out;
}

Result<std::vector<JudgedVariant>> judgeProfiles(const std::vector<CalibrationPair>& set,
                                                 const std::vector<EmotionProfile>& profiles) {
  const Judge judge = judgeOf(set, "");
  std::vector<JudgedVariant> out;
  for (const CalibrationPair& pair : set) {
    const auto profile =
        std::find_if(profiles.begin(), profiles.end(),
                     [&](const EmotionProfile& p) { return p.name == pair.emotion; });
    if (profile == profiles.end()) {
      return Error{pair.emotion, "no profile of that name to judge"};
    }
    Result<FeatureVector> generated = generatedChange(fitPairOf(pair), *profile);
    if (!generated) {
      return generated.error();
    }
    out.push_back(judged(judge, pair, *generated));
  }
  return out;
}

JudgeSummary summarize(const std::vector<JudgedVariant>& variants) {
  JudgeSummary s;
  std::vector<int> counts;
  for (const JudgedVariant& v : variants) {
    ++s.variants;
    s.correct_4way += v.label_4way == v.emotion ? 1 : 0;
    s.other_emotion_3way += v.label_3way != v.emotion ? 1 : 0;
    s.mean_strength += v.strength;
    auto it = std::find_if(s.emotion_strength.begin(), s.emotion_strength.end(),
                           [&](const auto& e) { return e.first == v.emotion; });
    if (it == s.emotion_strength.end()) {
      s.emotion_strength.emplace_back(v.emotion, 0.0);
      counts.push_back(0);
      it = s.emotion_strength.end() - 1;
    }
    it->second += v.strength;
    ++counts[static_cast<size_t>(it - s.emotion_strength.begin())];
  }
  if (s.variants > 0) {
    s.mean_strength /= s.variants;
  }
  for (size_t i = 0; i < counts.size(); ++i) {
    s.emotion_strength[i].second /= counts[i];
  }
  return s;
}

std::string judgeTable(const std::vector<JudgedVariant>& variants) {
  std::string out = "| content | emotion | 4-way | 3-way | strength | acted |\n"
                    "|---|---|---|---|---:|---:|\n";
  char line[256];
  for (const JudgedVariant& v : variants) {
    std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %.2f | %.2f |\n", v.content.c_str(),
                  v.emotion.c_str(), v.label_4way.c_str(), v.label_3way.c_str(), v.strength,
                  v.acted_strength);
    out += line;
  }
  const JudgeSummary s = summarize(variants);
  std::snprintf(line, sizeof line,
                "\n%d of %d as their emotion 4-way, %d as another emotion 3-way; strength %.2f "
                "on average",
                s.correct_4way, s.variants, s.other_emotion_3way, s.mean_strength);
  out += line;
  for (const auto& [emotion, strength] : s.emotion_strength) {
    std::snprintf(line, sizeof line, ", %s %.2f", emotion.c_str(), strength);
    out += line;
  }
  return out + ".\n";
}

} // namespace emotionize
