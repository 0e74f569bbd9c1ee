// Input discovery: files, recursive directories, @list files and stdin lists, sorted and
// de-duplicated so a batch does not depend on argument order.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "pipeline/input_list.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

class InputListTest : public ::testing::Test {
protected:
  void SetUp() override {
    root_ =
        fs::temp_directory_path() /
        ("emotionize-inputs-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "set" / "deep");
    touch("set/b.bvh");
    touch("set/a.GLB");
    touch("set/notes.txt");
    touch("set/deep/c.gltf");
    touch("set/deep/c.bin");
  }
  void TearDown() override { fs::remove_all(root_); }
  void touch(const std::string& relative) { std::ofstream(root_ / relative) << "x"; }
  [[nodiscard]] std::string at(const std::string& relative) const {
    return (root_ / relative).string();
  }

  fs::path root_;
  std::istringstream noStdin_;
};

TEST_F(InputListTest, DirectoryIsSearchedRecursivelyForMotionFilesInSortedOrder) {
  auto list = collectInputs({at("set")}, noStdin_);
  ASSERT_TRUE(list.ok()) << list.error().message();
  ASSERT_EQ(list->files.size(), 3U);
  EXPECT_EQ(list->files[0], root_ / "set/a.GLB");
  EXPECT_EQ(list->files[1], root_ / "set/b.bvh");
  EXPECT_EQ(list->files[2], root_ / "set/deep/c.gltf");
  EXPECT_TRUE(list->skipped.empty());
}

TEST_F(InputListTest, ArgumentOrderDoesNotChangeTheList) {
  auto forward = collectInputs({at("set/b.bvh"), at("set/deep/c.gltf")}, noStdin_);
  auto backward = collectInputs({at("set/deep/c.gltf"), at("set/b.bvh")}, noStdin_);
  ASSERT_TRUE(forward.ok() && backward.ok());
  EXPECT_EQ(forward->files, backward->files);
}

TEST_F(InputListTest, ExplicitFilesAreKeptEvenWhenMissingOrOfAnotherType) {
  // The reader reports these per file, so one typo does not stop the batch.
  auto list = collectInputs({at("set/notes.txt"), at("missing.bvh")}, noStdin_);
  ASSERT_TRUE(list.ok());
  EXPECT_EQ(list->files.size(), 2U);
}

TEST_F(InputListTest, ListFileAndStdinListAreRead) {
  std::ofstream(root_ / "list.txt") << "# comment\n\n  " << at("set/b.bvh") << "  \r\n"
                                    << at("set/deep") << "\n";
  std::istringstream stdinList(at("set/a.GLB") + "\n");
  auto list = collectInputs({"@" + at("list.txt"), "-"}, stdinList);
  ASSERT_TRUE(list.ok()) << list.error().message();
  ASSERT_EQ(list->files.size(), 3U);
  EXPECT_EQ(list->files[2], root_ / "set/deep/c.gltf");
}

TEST_F(InputListTest, FileNamedTwiceIsProcessedOnceAndReportedSkipped) {
  auto list = collectInputs({at("set"), at("set/deep/../b.bvh")}, noStdin_);
  ASSERT_TRUE(list.ok());
  EXPECT_EQ(list->files.size(), 3U);
  ASSERT_EQ(list->skipped.size(), 1U);
  EXPECT_NE(list->skipped[0].reason.find("named more than once"), std::string::npos);
}

TEST_F(InputListTest, MissingListFileIsAnError) {
  auto list = collectInputs({"@" + at("nope.txt")}, noStdin_);
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.error().message(),
            at("nope.txt") + ": cannot open the file: No such file or directory");
}

TEST_F(InputListTest, NoMotionFileAtAllIsAnError) {
  fs::create_directories(root_ / "empty");
  auto list = collectInputs({at("empty")}, noStdin_);
  ASSERT_FALSE(list.ok());
  EXPECT_NE(list.error().message().find("no input files"), std::string::npos);
}

TEST_F(InputListTest, MotionExtensionsAreCaseInsensitive) {
  EXPECT_TRUE(hasMotionExtension("a.BVH"));
  EXPECT_TRUE(hasMotionExtension("a.Gltf"));
  EXPECT_TRUE(hasMotionExtension("a.glb"));
  EXPECT_TRUE(hasMotionExtension("a.FBX"));
  EXPECT_TRUE(hasMotionExtension("a.dae"));
  EXPECT_FALSE(hasMotionExtension("a.bin"));
  EXPECT_FALSE(hasMotionExtension("bvh"));
}

} // namespace
} // namespace emotionize
