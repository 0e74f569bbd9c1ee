// Golden-file regression: for each sample in samples/ and each profile of tests/golden/profiles/
// (the shipped profiles frozen, so that refitting those with scripts/calibrate does not move the
// golden files: only an algorithm change does), the report and a digest of sampled joint
// transforms of the variant are compared with tests/golden/.
//
// Tolerances (not bytes, so harmless floating-point noise across compilers passes):
// - digest: joint translations within 1e-4 m, rotation quaternion components within 1e-4
//   (about 0.01 degrees); fps and frame counts exact; joint and clip names exact.
// - report: numbers within 1e-4 absolute + 1e-4 relative; strings, keys (and their order),
//   booleans and array lengths exact. Paths that depend on the checkout's place are written as
//   "<samples>/walk.bvh" and "<profiles>/sad.json" (outputs are already named relative to the
//   report).
// After an intended change, scripts/update-golden rewrites the files (this test with
// EMOTIONIZE_UPDATE_GOLDEN=1) and prints, per file, how many values changed and the largest
// change with its JSON path; they are pretty JSON with one value per line, so the diff shows
// what moved.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kDigestFrames = 8; // sampled evenly, first and last included

bool updating() {
  const char* flag = std::getenv("EMOTIONIZE_UPDATE_GOLDEN");
  return flag != nullptr && std::string(flag) == "1";
}

fs::path goldenDir() {
  return sourceDir() / "tests/golden";
}

fs::path profilesDir() {
  return goldenDir() / "profiles";
}

double rounded(double value) {
  return std::round(value * 1e6) / 1e6;
}

// Every clip's sampled local transforms, by joint name.
Json digestOf(const MotionFile& file) {
  Json clips = Json::array();
  for (const Clip& clip : file.clips) {
    Json samples = Json::array();
    const int frames = clip.frameCount();
    for (int s = 0; s < kDigestFrames && frames > 0; ++s) {
      const int frame = frames == 1 ? 0 : s * (frames - 1) / (kDigestFrames - 1);
      if (!samples.empty() && samples.back()["frame"] == frame) {
        continue;
      }
      Json joints = Json::object();
      for (int j = 0; j < clip.jointCount(); ++j) {
        const Transform& local = clip.local(frame, j);
        const auto xyzw = quatToXyzw(local.rotation);
        joints[clip.skeleton.names[j]] = {
            {"t",
             {rounded(local.translation.x), rounded(local.translation.y),
              rounded(local.translation.z)}},
            {"r", {rounded(xyzw[0]), rounded(xyzw[1]), rounded(xyzw[2]), rounded(xyzw[3])}}};
      }
      samples.push_back({{"frame", frame}, {"joints", joints}});
    }
    clips.push_back({{"name", clip.name},
                     {"fps", rounded(clip.fps)},
                     {"frames", frames},
                     {"joints", clip.jointCount()},
                     {"samples", samples}});
  }
  return {{"clips", clips}};
}

// Replaces the machine-specific folders in every string with placeholders.
using PathPrefixes = std::vector<std::pair<std::string, std::string>>; // prefix, placeholder

void relativizePaths(Json& json, const PathPrefixes& prefixes) {
  if (json.is_structured()) {
    for (auto& child : json) {
      relativizePaths(child, prefixes);
    }
    return;
  }
  if (!json.is_string()) {
    return;
  }
  std::string text = json.get<std::string>();
  for (const auto& [prefix, name] : prefixes) {
    if (text.rfind(prefix, 0) == 0) {
      text = name + text.substr(prefix.size());
    }
  }
  json = text;
}

// Appends one line per difference beyond the tolerances, with its JSON path.
void compare(const Json& actual, const Json& expected, double absolute, double relative,
             const std::string& path, std::vector<std::string>& differences) {
  if (differences.size() > 20) {
    return;
  }
  if (expected.is_number() && actual.is_number()) {
    const double a = actual.get<double>();
    const double e = expected.get<double>();
    if (!(std::abs(a - e) <= absolute + relative * std::abs(e))) {
      differences.push_back(path + ": " + std::to_string(a) + ", expected " + std::to_string(e));
    }
    return;
  }
  if (actual.type() != expected.type()) {
    differences.push_back(path + ": " + actual.dump() + ", expected " + expected.dump());
    return;
  }
  if (expected.is_object()) {
    auto a = actual.begin();
    auto e = expected.begin();
    for (; a != actual.end() && e != expected.end(); ++a, ++e) {
      if (a.key() != e.key()) {
        differences.push_back(path + ": key '" + a.key() + "', expected '" + e.key() + "'");
        return;
      }
      compare(a.value(), e.value(), absolute, relative, path + "/" + e.key(), differences);
    }
    if (actual.size() != expected.size()) {
      differences.push_back(path + ": " + std::to_string(actual.size()) + " keys, expected " +
                            std::to_string(expected.size()));
    }
  } else if (expected.is_array()) {
    if (actual.size() != expected.size()) {
      differences.push_back(path + ": " + std::to_string(actual.size()) + " elements, expected " +
                            std::to_string(expected.size()));
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      compare(actual[i], expected[i], absolute, relative, path + "/" + std::to_string(i),
              differences);
    }
  } else if (actual != expected) {
    differences.push_back(path + ": " + actual.dump() + ", expected " + expected.dump());
  }
}

// What an update changes in one file: values that differ, and the largest numeric change.
struct Changes {
  int values = 0;
  double largest = 0.0;
  std::string largest_at;
  std::string first_other; // the first change that is not a number's (a key, a string, a size)
};

void collectChanges(const Json& actual, const Json& expected, const std::string& path,
                    Changes& changes) {
  if (expected.is_number() && actual.is_number()) {
    const double change = std::abs(actual.get<double>() - expected.get<double>());
    if (change > 0.0) {
      ++changes.values;
      if (change > changes.largest) {
        changes.largest = change;
        changes.largest_at = path;
      }
    }
    return;
  }
  const bool sameShape = actual.type() == expected.type() && actual.size() == expected.size();
  if (sameShape && expected.is_object()) {
    for (auto a = actual.begin(), e = expected.begin(); e != expected.end(); ++a, ++e) {
      if (a.key() != e.key()) {
        ++changes.values;
        changes.first_other =
            changes.first_other.empty() ? path + "/" + e.key() : changes.first_other;
        return;
      }
      collectChanges(a.value(), e.value(), path + "/" + e.key(), changes);
    }
  } else if (sameShape && expected.is_array()) {
    for (std::size_t i = 0; i < expected.size(); ++i) {
      collectChanges(actual[i], expected[i], path + "/" + std::to_string(i), changes);
    }
  } else if (actual != expected) {
    ++changes.values;
    changes.first_other = changes.first_other.empty() ? path : changes.first_other;
  }
}

// One line per rewritten file, for scripts/update-golden's review.
void printChanges(const fs::path& golden, const Json& actual) {
  if (!fs::exists(golden)) {
    std::printf("update-golden: %s: new\n", golden.filename().c_str());
    return;
  }
  Changes changes;
  collectChanges(actual, Json::parse(readText(golden)), "", changes);
  std::printf("update-golden: %s: %d values changed", golden.filename().c_str(), changes.values);
  if (changes.largest > 0.0) {
    std::printf(", largest numeric change %.6g at %s", changes.largest, changes.largest_at.c_str());
  }
  if (!changes.first_other.empty()) {
    std::printf(", other changes from %s", changes.first_other.c_str());
  }
  std::printf("\n");
}

void checkGolden(const Json& actual, const std::string& name, double absolute, double relative) {
  const fs::path golden = goldenDir() / name;
  if (updating()) {
    fs::create_directories(goldenDir());
    printChanges(golden, actual);
    std::ofstream(golden) << actual.dump(2) << "\n";
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run scripts/update-golden";
  const Json expected = Json::parse(readText(golden));
  std::vector<std::string> differences;
  compare(actual, expected, absolute, relative, "", differences);
  std::string all;
  for (const std::string& line : differences) {
    all += "  " + line + "\n";
  }
  EXPECT_TRUE(differences.empty()) << name << " differs from " << golden << ":\n"
                                   << all << "(after an intended change: scripts/update-golden)";
}

class GoldenTest : public ScratchTest {};

TEST_F(GoldenTest, EverySampleWithEveryGoldenProfile) {
  std::vector<std::string> emotions;
  std::string emotionList;
  for (const auto& entry : fs::directory_iterator(profilesDir())) {
    if (entry.path().extension() == ".json") {
      emotions.push_back(entry.path().stem().string());
    }
  }
  std::sort(emotions.begin(), emotions.end());
  for (const std::string& emotion : emotions) {
    emotionList +=
        (emotionList.empty() ? "" : ",") + (profilesDir() / (emotion + ".json")).string();
  }
  ASSERT_GE(emotions.size(), 4U);
  std::vector<fs::path> samples;
  for (const auto& entry : fs::directory_iterator(sourceDir() / "samples")) {
    const std::string extension = entry.path().extension().string();
    if (extension == ".bvh" || extension == ".gltf" || extension == ".glb") {
      samples.push_back(entry.path());
    }
  }
  std::sort(samples.begin(), samples.end());
  ASSERT_FALSE(samples.empty());

  const fs::path out = scratch_ / "out";
  const CliResult result = run(quoted(sourceDir() / "samples") + " --jobs 1 --emotion " +
                               quoted(fs::path(emotionList)) + " -o " + quoted(out));
  ASSERT_EQ(result.exit_code, 0) << result.err;

  for (const fs::path& sample : samples) {
    const std::string stem = sample.stem().string();
    SCOPED_TRACE(sample.filename().string());
    Json report = Json::parse(readText(out / (stem + ".report.json")));
    // Paths that depend on where the checkout and the test's folder are.
    relativizePaths(report, {{(sourceDir() / "samples").string(), "<samples>"},
                             {out.string(), "<out>"},
                             {profilesDir().string(), "<profiles>"}});
    checkGolden(report, stem + ".report.json", 1e-4, 1e-4);
    for (const std::string& emotion : emotions) {
      const std::string extension = sample.extension() == ".gltf" ? "gltf" : "glb";
      auto variant = readMotionFile(out / (stem + "." + emotion + "." + extension), {});
      ASSERT_TRUE(variant.ok()) << variant.error().message();
      checkGolden(digestOf(*variant), stem + "." + emotion + ".digest.json", 1e-4, 0.0);
    }
  }
}

} // namespace
} // namespace emotionize::test
