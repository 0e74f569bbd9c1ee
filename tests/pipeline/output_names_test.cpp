// Output names, and the checks that no output overwrites an input or another output.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "pipeline/output_names.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

TEST(OutputNamesTest, DefaultPatternNextToTheInput) {
  const OutputPaths paths = outputPathsFor("clips/walk.bvh", {"sad", "angry"}, "glb", {});
  ASSERT_EQ(paths.variants.size(), 2U);
  EXPECT_EQ(paths.variants[0], fs::path("clips/walk.sad.glb"));
  EXPECT_EQ(paths.variants[1], fs::path("clips/walk.angry.glb"));
  EXPECT_EQ(paths.report, fs::path("clips/walk.report.json"));
}

TEST(OutputNamesTest, PatternAndOutDir) {
  const OutputPaths paths =
      outputPathsFor("clips/walk.gltf", {"happy"}, "gltf", {"{emotion}-{stem}.{ext}", "out"});
  EXPECT_EQ(paths.variants[0], fs::path("out/happy-walk.gltf"));
  EXPECT_EQ(paths.report, fs::path("out/walk.report.json"));
}

TEST(OutputNamesTest, PatternErrors) {
  EXPECT_TRUE(checkNamePattern("{stem}_{emotion}.{ext}").ok());
  struct Case {
    const char* pattern;
    const char* message;
  };
  for (const Case& c : {
           Case{"", "--name-pattern: the name pattern is empty"},
           Case{"{stem}.{mood}.{ext}",
                "--name-pattern: '{stem}.{mood}.{ext}': unknown "
                "placeholder '{mood}' (expected {stem}, {emotion} or {ext})"},
           Case{"{stem}.{emotion", "--name-pattern: '{stem}.{emotion': unknown placeholder "
                                   "'{emotion' (expected {stem}, {emotion} or {ext})"},
           Case{"{stem}}.glb", "--name-pattern: '{stem}}.glb': unmatched '}' at column 7"},
           Case{"out/{stem}.glb", "--name-pattern: 'out/{stem}.glb' holds a path separator; a "
                                  "pattern names a file, use -o/--out-dir for the folder"},
       }) {
    Status status = checkNamePattern(c.pattern);
    ASSERT_FALSE(status.ok()) << c.pattern;
    EXPECT_EQ(status.error().message(), c.message);
  }
}

class OutputPlanTest : public ::testing::Test {
protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("emotionize-plan-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "a");
    fs::create_directories(root_ / "b");
    std::ofstream(root_ / "a/walk.gltf") << "x";
    std::ofstream(root_ / "b/walk.gltf") << "x";
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(OutputPlanTest, PatternPointingAtTheInputIsRefused) {
  const fs::path input = root_ / "a/walk.gltf";
  const OutputPaths outputs = outputPathsFor(input, {"sad"}, "gltf", {"{stem}.{ext}", {}});
  Status status = checkOutputPlan({input}, {outputs});
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message(), input.string() + ": this output of " + input.string() +
                                          " would overwrite the input " + input.string() +
                                          "; choose another --name-pattern or -o/--out-dir");
}

TEST_F(OutputPlanTest, LinkToAnInputIsRefused) {
  const fs::path input = root_ / "a/walk.gltf";
  fs::create_symlink(input, root_ / "b/walk.sad.gltf");
  const OutputPaths outputs =
      outputPathsFor(input, {"sad"}, "gltf", {kDefaultNamePattern, root_ / "b"});
  Status status = checkOutputPlan({input}, {outputs});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message().find("would overwrite the input " + input.string()),
            std::string::npos);
}

TEST_F(OutputPlanTest, SameStemIntoOneOutDirCollides) {
  const std::vector<fs::path> inputs = {root_ / "a/walk.gltf", root_ / "b/walk.gltf"};
  const OutputNaming naming{kDefaultNamePattern, root_ / "out"};
  Status status = checkOutputPlan(inputs, {outputPathsFor(inputs[0], {"sad"}, "gltf", naming),
                                           outputPathsFor(inputs[1], {"sad"}, "gltf", naming)});
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message(),
            (root_ / "out/walk.sad.gltf").string() + ": two outputs would share this path (from " +
                inputs[0].string() + " and " + inputs[1].string() +
                "); use a --name-pattern with {stem} and {emotion}, or separate runs");
}

TEST_F(OutputPlanTest, PatternWithoutEmotionCollidesForTwoEmotions) {
  const fs::path input = root_ / "a/walk.gltf";
  Status status = checkOutputPlan(
      {input}, {outputPathsFor(input, {"sad", "happy"}, "glb", {"{stem}.{ext}", root_ / "out"})});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message().find("two outputs would share this path"), std::string::npos);
}

TEST_F(OutputPlanTest, DistinctOutputsPass) {
  const std::vector<fs::path> inputs = {root_ / "a/walk.gltf", root_ / "b/walk.gltf"};
  Status status =
      checkOutputPlan(inputs, {outputPathsFor(inputs[0], {"sad", "happy"}, "gltf", {}),
                               outputPathsFor(inputs[1], {"sad", "happy"}, "gltf", {})});
  EXPECT_TRUE(status.ok()) << status.error().message();
}

} // namespace
} // namespace emotionize
