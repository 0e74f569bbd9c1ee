// scripts/gnu-parallel-example.sh, run locally on three inputs split over two shards: it must
// write exactly what one plain run writes, and pass on the exit code.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

class ParallelExampleTest : public ScratchTest {
protected:
  void SetUp() override {
    ScratchTest::SetUp();
    if (std::system("command -v parallel > /dev/null 2>&1") != 0) {
      GTEST_SKIP() << "GNU parallel is not on PATH (apt-get install parallel to run this test)";
    }
    fs::create_directories(scratch_ / "in");
    fs::copy_file(sourceDir() / "samples/walk.bvh", scratch_ / "in/walk.bvh");
    fs::copy_file(sourceDir() / "samples/walk.bvh", scratch_ / "in/walk2.bvh");
    fs::copy_file(sourceDir() / "samples/wave.gltf", scratch_ / "in/wave.gltf");
  }

  int runScript(const std::string& arguments) {
    const std::string command = "SHARDS=2 EMOTIONIZE='" + std::string(EMOTIONIZE_BINARY) + "' '" +
                                (sourceDir() / "scripts/gnu-parallel-example.sh").string() + "' " +
                                arguments + " > " + quoted(scratch_ / "log") + " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(ParallelExampleTest, ShardedRunEqualsOnePlainRun) {
  ASSERT_EQ(runScript(quoted(scratch_ / "out") + " " + quoted(scratch_ / "in") +
                      " -- --emotion sad,happy --quiet"),
            0)
      << readText(scratch_ / "log");
  ASSERT_EQ(run(quoted(scratch_ / "in") + " --emotion sad,happy -o " + quoted(scratch_ / "plain"))
                .exit_code,
            0);
  const auto names = fileNames(scratch_ / "plain", true);
  EXPECT_EQ(names.size(), 9U);
  ASSERT_EQ(fileNames(scratch_ / "out", true), names);
  for (const std::string& name : names) {
    EXPECT_TRUE(readText(scratch_ / "out" / name) == readText(scratch_ / "plain" / name)) << name;
  }
}

TEST_F(ParallelExampleTest, WorstShardExitCodeIsPassedOn) {
  fs::copy_file(testData("bvh/truncated.bvh"), scratch_ / "in/truncated.bvh");
  EXPECT_EQ(runScript(quoted(scratch_ / "out") + " " + quoted(scratch_ / "in") +
                      " -- --emotion sad --quiet"),
            2)
      << readText(scratch_ / "log");
  EXPECT_TRUE(fs::exists(scratch_ / "out/walk.sad.glb"));
}

} // namespace
} // namespace emotionize::test
