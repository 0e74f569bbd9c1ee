// Batch behaviour through the real executable on the two samples: same bytes whatever --jobs,
// shards that add up to the whole batch, dry runs that write nothing, input lists on standard
// input, and a successful run's outputs (readable by our own reader, one per emotion, plus the
// report).

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

// Relative name -> bytes of every regular file under `folder`.
std::map<std::string, std::string> folderContents(const fs::path& folder) {
  std::map<std::string, std::string> contents;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) {
      contents[fs::relative(entry.path(), folder).string()] = readText(entry.path());
    }
  }
  return contents;
}

class BatchCliTest : public ScratchTest {
protected:
  std::string samples() const {
    return quoted(sourceDir() / "samples/walk.bvh") + " " +
           quoted(sourceDir() / "samples/wave.gltf");
  }
};

TEST_F(BatchCliTest, ConvertsEverySampleWithEveryEmotionAndWritesReports) {
  const CliResult result =
      run(samples() + " --emotion sad,angry,happy -o " + quoted(scratch_ / "out"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("summary: 2 converted, 0 failed, 0 skipped"), std::string::npos)
      << result.err;
  const std::vector<std::string> expected = {
      "walk.angry.glb",  "walk.happy.glb",  "walk.report.json", "walk.sad.glb",
      "wave.angry.gltf", "wave.happy.gltf", "wave.report.json", "wave.sad.gltf"};
  EXPECT_EQ(fileNames(scratch_ / "out", true), expected);
  for (const char* name : {"walk.sad.glb", "wave.sad.gltf"}) {
    auto file = readMotionFile(scratch_ / "out" / name, {});
    ASSERT_TRUE(file.ok()) << name << ": " << file.error().message();
    EXPECT_FALSE(file->clips.empty()) << name;
  }
}

TEST_F(BatchCliTest, DefaultEmotionsAreEveryShippedOneButNeutral) {
  const CliResult result =
      run(quoted(sourceDir() / "samples/walk.bvh") + " -o " + quoted(scratch_ / "out"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(scratch_ / "out/walk.sad.glb"));
  EXPECT_TRUE(fs::exists(scratch_ / "out/walk.angry.glb"));
  EXPECT_TRUE(fs::exists(scratch_ / "out/walk.happy.glb"));
  EXPECT_FALSE(fs::exists(scratch_ / "out/walk.neutral.glb"));
}

TEST_F(BatchCliTest, FormatAndNamePatternChooseTheOutputName) {
  const CliResult result =
      run(quoted(sourceDir() / "samples/walk.bvh") +
          " --emotion sad --format gltf --name-pattern '{emotion}_{stem}.{ext}'"
          " -o " +
          quoted(scratch_ / "out"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(scratch_ / "out/sad_walk.gltf"));
}

TEST_F(BatchCliTest, SameBytesWithOneOrTwoJobs) {
  const std::string common = samples() + " --emotion sad,happy --jobs ";
  ASSERT_EQ(run(common + "1 -o " + quoted(scratch_ / "one")).exit_code, 0);
  ASSERT_EQ(run(common + "2 -o " + quoted(scratch_ / "two")).exit_code, 0);
  const auto one = folderContents(scratch_ / "one");
  const auto two = folderContents(scratch_ / "two");
  EXPECT_EQ(one.size(), 6U);
  ASSERT_EQ(one.size(), two.size());
  for (const auto& [name, bytes] : one) {
    ASSERT_TRUE(two.count(name) == 1) << name;
    EXPECT_TRUE(bytes == two.at(name)) << name << " differs between --jobs 1 and --jobs 2";
  }
}

TEST_F(BatchCliTest, ShardsTogetherGiveTheWholeBatchExactly) {
  // Five inputs (copies of the samples under other names) so three shards are uneven.
  fs::create_directories(scratch_ / "in");
  for (const char* stem : {"a", "b", "c"}) {
    fs::copy_file(sourceDir() / "samples/walk.bvh", scratch_ / "in" / (std::string(stem) + ".bvh"));
  }
  for (const char* stem : {"d", "e"}) {
    fs::copy_file(sourceDir() / "samples/wave.gltf",
                  scratch_ / "in" / (std::string(stem) + ".gltf"));
  }
  const std::string common = quoted(scratch_ / "in") + " --emotion sad ";
  ASSERT_EQ(run(common + "-o " + quoted(scratch_ / "full")).exit_code, 0);
  std::map<std::string, std::string> united;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = scratch_ / ("shard" + std::to_string(k));
    const CliResult result = run(common + "--shard " + std::to_string(k) + "/3 -o " + quoted(out));
    ASSERT_EQ(result.exit_code, 0) << result.err;
    for (const auto& [name, bytes] : folderContents(out)) {
      EXPECT_TRUE(united.emplace(name, bytes).second) << name << " is in two shards";
    }
  }
  const auto full = folderContents(scratch_ / "full");
  EXPECT_EQ(full.size(), 10U);
  ASSERT_EQ(united.size(), full.size());
  for (const auto& [name, bytes] : full) {
    ASSERT_TRUE(united.count(name) == 1) << name << " is in no shard";
    EXPECT_TRUE(united.at(name) == bytes) << name;
  }
}

TEST_F(BatchCliTest, DryRunWritesNothing) {
  const CliResult result =
      run(samples() + " --emotion sad --dry-run -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("summary (dry run): 2 converted"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(scratch_ / "out"));
}

TEST_F(BatchCliTest, DryRunStillReportsBrokenInputs) {
  const CliResult result = run(quoted(testData("bvh/truncated.bvh")) +
                               " --emotion sad --dry-run -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_FALSE(fs::exists(scratch_ / "out"));
}

TEST_F(BatchCliTest, ListOnStandardInputAndDuplicatesSkipped) {
  const std::string list = (sourceDir() / "samples/walk.bvh").string() + "\n" +
                           (sourceDir() / "samples/../samples/walk.bvh").string() + "\n";
  const CliResult result = run("- --emotion sad -o " + quoted(scratch_ / "out"), list);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("summary: 1 converted, 0 failed, 1 skipped"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("skipped: "), std::string::npos) << result.err;
  EXPECT_TRUE(fs::exists(scratch_ / "out/walk.sad.glb"));
}

TEST_F(BatchCliTest, JsonLogLines) {
  const CliResult result = run(quoted(testData("bvh/truncated.bvh")) +
                               " --emotion sad --log-format json -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 2);
  std::istringstream lines(result.err);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ASSERT_FALSE(line.empty());
    ASSERT_EQ(line.front(), '{') << line;
    EXPECT_NE(line.find("\"level\":"), std::string::npos) << line;
    EXPECT_NE(line.find("\"message\":"), std::string::npos) << line;
    ++count;
  }
  EXPECT_GE(count, 2);
  EXPECT_NE(result.err.find("\"level\":\"error\",\"message\":\"summary: 0 converted, 1 failed"),
            std::string::npos)
      << result.err;
}

TEST_F(BatchCliTest, QuietShowsOnlyErrors) {
  const CliResult ok = run(quoted(sourceDir() / "samples/walk.bvh") + " --emotion sad --quiet -o " +
                           quoted(scratch_ / "out"));
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_EQ(ok.err, "");
}

TEST_F(BatchCliTest, ListEmotions) {
  const CliResult result = run("--list-emotions");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"angry\t", "happy\t", "neutral\t", "sad\t"}) {
    EXPECT_NE(result.out.find(name), std::string::npos) << result.out;
  }
}

} // namespace
} // namespace emotionize::test
