// Every error path of the main command, through the real executable: the message and the exit
// code (1 usage/configuration before any work, 2 an input failed, 3 an output not written).
// Usage errors must leave no output at all.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

class ConvertErrorsTest : public ScratchTest {
protected:
  // Runs with the sample walk as input and out-dir in the scratch folder, expecting a usage
  // error whose message contains `message`, and nothing written.
  void expectUsageError(const std::string& arguments, const std::string& message) {
    const CliResult result = run(quoted(sourceDir() / "samples/walk.bvh") + " -o " +
                                 quoted(scratch_ / "out") + " " + arguments);
    EXPECT_EQ(result.exit_code, 1) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos)
        << arguments << "\nexpected: " << message << "\nstderr: " << result.err;
    EXPECT_FALSE(fs::exists(scratch_ / "out")) << arguments;
  }
};

TEST_F(ConvertErrorsTest, NoInputIsAUsageError) {
  const CliResult result = run("");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("error: no input files"), std::string::npos) << result.err;
}

TEST_F(ConvertErrorsTest, UnknownFlagIsAUsageError) {
  const CliResult result = run(quoted(sourceDir() / "samples/walk.bvh") + " --frobnicate");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("--frobnicate"), std::string::npos) << result.err;
}

TEST_F(ConvertErrorsTest, UnknownEmotion) {
  expectUsageError("--emotion sadd", "error: --emotion: unknown emotion 'sadd'; did you mean "
                                     "'sad'?");
}

TEST_F(ConvertErrorsTest, MissingProfileFile) {
  expectUsageError("--emotion " + quoted(scratch_ / "proud.json"),
                   "error: " + (scratch_ / "proud.json").string() +
                       ": cannot open the file: No such file or directory");
}

TEST_F(ConvertErrorsTest, BadProfileFile) {
  std::ofstream(scratch_ / "proud.json") << R"({"name": "proud", "speed": {"tempo": 2}})";
  expectUsageError("--emotion " + quoted(scratch_ / "proud.json"),
                   (scratch_ / "proud.json").string() + ": /speed/tempo: unknown key");
}

TEST_F(ConvertErrorsTest, IntensityOutOfRange) {
  expectUsageError("--intensity 2.5", "error: --intensity: expected a number in [0, 2], got 2.5");
  expectUsageError("--intensity -1", "error: --intensity: expected a number in [0, 2], got -1");
}

TEST_F(ConvertErrorsTest, UnknownModifier) {
  expectUsageError("--only speed,tempo", "error: --only: unknown modifier 'tempo' (expected one of "
                                         "range, posture, trunk, shoulders, arms, stride, speed)");
  expectUsageError("--skip postur", "error: --skip: unknown modifier 'postur' (expected one of "
                                    "range, posture, trunk, shoulders, arms, stride, speed)");
}

TEST_F(ConvertErrorsTest, OnlyAndSkipExcludeEachOther) {
  expectUsageError("--only speed --skip range", "--only excludes --skip");
}

TEST_F(ConvertErrorsTest, BadFormat) {
  expectUsageError("--format fbx", "error: --format: expected glb, gltf or bvh, got 'fbx'");
}

TEST_F(ConvertErrorsTest, BadUpAxisAndCombinations) {
  expectUsageError("--up x", "error: --up: expected auto, y or z, got 'x'");
  expectUsageError("--combine --name-pattern '{stem}-{emotion}.{ext}'",
                   "error: --combine: --combine names its file {stem}.emotions.{ext}; leave out "
                   "--name-pattern");
  expectUsageError("--clip-name '{name}_{mood}'",
                   "error: --clip-name: '{name}_{mood}': unknown placeholder '{mood}' (expected "
                   "{name}, {emotion} or {index})");
}

TEST_F(ConvertErrorsTest, BadJobsAndScale) {
  expectUsageError("--jobs -2", "error: --jobs: expected a positive number of jobs (or 0 for one "
                                "per core), got -2");
  expectUsageError("--bvh-scale 0", "error: --bvh-scale: expected a positive scale to metres");
}

TEST_F(ConvertErrorsTest, BadShard) {
  expectUsageError("--shard 4/3", "error: --shard: shard 4 of 3 does not exist (K must be 1..3)");
  expectUsageError("--shard half", "error: --shard: expected K/N with positive integers");
}

TEST_F(ConvertErrorsTest, BadNamePattern) {
  expectUsageError("--name-pattern '{stem}.{mood}.{ext}'",
                   "error: --name-pattern: '{stem}.{mood}.{ext}': unknown placeholder '{mood}'");
}

TEST_F(ConvertErrorsTest, MissingListFile) {
  expectUsageError("@" + quoted(scratch_ / "list.txt"),
                   "error: " + (scratch_ / "list.txt").string() +
                       ": cannot open the file: No such file or directory");
}

TEST_F(ConvertErrorsTest, OutputThatWouldOverwriteTheInputIsRefused) {
  const fs::path input = scratch_ / "wave.gltf";
  fs::copy_file(sourceDir() / "samples/wave.gltf", input);
  const std::string before = readText(input);
  const CliResult result = run(quoted(input) + " --emotion sad --name-pattern '{stem}.{ext}'");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("would overwrite the input " + input.string()), std::string::npos)
      << result.err;
  EXPECT_EQ(readText(input), before);
}

TEST_F(ConvertErrorsTest, TwoInputsWithOneStemIntoOneFolderCollide) {
  fs::create_directories(scratch_ / "a");
  fs::create_directories(scratch_ / "b");
  fs::copy_file(sourceDir() / "samples/walk.bvh", scratch_ / "a/walk.bvh");
  fs::copy_file(sourceDir() / "samples/walk.bvh", scratch_ / "b/walk.bvh");
  const CliResult result = run(quoted(scratch_ / "a") + " " + quoted(scratch_ / "b") +
                               " --emotion sad -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("two outputs would share this path"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(scratch_ / "out"));
}

TEST_F(ConvertErrorsTest, BrokenAndMissingInputsFailButOthersAreConverted) {
  const fs::path broken = testData("bvh/truncated.bvh");
  const fs::path missing = scratch_ / "missing.bvh";
  const CliResult result =
      run(quoted(broken) + " " + quoted(missing) + " " + quoted(sourceDir() / "samples/walk.bvh") +
          " --emotion sad -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("summary: 1 converted, 2 failed, 0 skipped"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("failed: " + broken.string() + ": " + broken.string() + ":"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("failed: " + missing.string() + ": "), std::string::npos) << result.err;
  EXPECT_TRUE(fs::exists(scratch_ / "out/walk.sad.glb"));
  EXPECT_FALSE(fs::exists(scratch_ / "out/truncated.sad.glb"));
}

TEST_F(ConvertErrorsTest, NonHumanoidFails) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/Fox/Fox.glb");
  const CliResult result =
      run(quoted(sharedData("gltf/Fox/Fox.glb")) + " --emotion sad -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("failed: " + sharedData("gltf/Fox/Fox.glb").string()),
            std::string::npos)
      << result.err;
  EXPECT_TRUE(fileNames(scratch_ / "out").empty());
}

TEST_F(ConvertErrorsTest, UnwritableOutputIsExitCode3) {
  // A folder where the output file should go: the rename fails (root ignores permissions, so a
  // read-only folder would not do).
  fs::create_directories(scratch_ / "out/walk.sad.glb");
  const CliResult result = run(quoted(sourceDir() / "samples/walk.bvh") + " --emotion sad -o " +
                               quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("not written: " + (sourceDir() / "samples/walk.bvh").string() + ": " +
                            (scratch_ / "out/walk.sad.glb").string()),
            std::string::npos)
      << result.err;
  EXPECT_EQ(fileNames(scratch_ / "out", true), std::vector<std::string>{"walk.sad.glb"});
}

} // namespace
} // namespace emotionize::test
