// Killing the main command in the middle of a large batch leaves no partial output.
// SIGTERM (and SIGINT) are handled: no new write starts, writes in flight finish, then the
// process ends as killed by the signal, leaving only complete files and no temporary ones.
// SIGKILL cannot be handled: a write in flight may then leave its temporary file, but only
// under the writer's temporary name (".emotionize-<host>-<pid>-<n>.tmp", usually not even that,
// since writes go to an unnamed O_TMPFILE), never under a final output name, because a final name
// only ever appears by rename of a complete file.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

constexpr int kCopies = 300; // enough for a run of several seconds

class InterruptTest : public ScratchTest {
protected:
  void SetUp() override {
    ScratchTest::SetUp();
    fs::create_directories(scratch_ / "in");
    for (int i = 0; i < kCopies; ++i) {
      fs::copy_file(sourceDir() / "samples/walk.bvh",
                    scratch_ / "in" / ("walk" + std::to_string(1000 + i) + ".bvh"));
    }
  }

  // Starts a batch, waits until it has written a few files, sends `signal`; returns the
  // wait status.
  int killMidway(int signal) {
    const pid_t child = ::fork();
    if (child == 0) {
      const std::string in = (scratch_ / "in").string();
      const std::string out = (scratch_ / "out").string();
      const int devnull = ::open("/dev/null", O_WRONLY);
      ::dup2(devnull, STDERR_FILENO);
      ::execl(EMOTIONIZE_BINARY, EMOTIONIZE_BINARY, in.c_str(), "--emotion", "sad,angry,happy",
              "--jobs", "2", "-o", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (fileNames(scratch_ / "out").size() < 12 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(child, signal);
    int status = 0;
    ::waitpid(child, &status, 0);
    return status;
  }

  // Every file under a final name is complete: variants read back, reports parse.
  void expectOnlyCompleteFiles() {
    const auto names = fileNames(scratch_ / "out");
    EXPECT_GE(names.size(), 12U);
    EXPECT_LT(names.size(), static_cast<std::size_t>(kCopies) * 4)
        << "the batch finished before it was killed: nothing was tested";
    for (const std::string& name : names) {
      const fs::path path = scratch_ / "out" / name;
      if (path.extension() == ".json") {
        EXPECT_FALSE(nlohmann::json::parse(readText(path), nullptr, false).is_discarded()) << name;
      } else {
        auto file = readMotionFile(path, {});
        EXPECT_TRUE(file.ok()) << name << ": " << file.error().message();
      }
    }
  }
};

TEST_F(InterruptTest, SigtermLeavesNoPartialOrTemporaryFile) {
  const int status = killMidway(SIGTERM);
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  expectOnlyCompleteFiles();
  for (const std::string& name : fileNames(scratch_ / "out", true)) {
    EXPECT_NE(name.front(), '.') << "temporary file left: " << name;
  }
}

TEST_F(InterruptTest, SigintLeavesNoPartialOrTemporaryFile) {
  const int status = killMidway(SIGINT);
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  expectOnlyCompleteFiles();
  for (const std::string& name : fileNames(scratch_ / "out", true)) {
    EXPECT_NE(name.front(), '.') << "temporary file left: " << name;
  }
}

TEST_F(InterruptTest, SigkillLeavesNoPartialFileUnderAFinalName) {
  const int status = killMidway(SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status));
  expectOnlyCompleteFiles();
  for (const std::string& name : fileNames(scratch_ / "out", true)) {
    if (name.front() == '.') {
      EXPECT_EQ(name.rfind(".emotionize-", 0), 0U) << "unexpected hidden file: " << name;
    }
  }
}

} // namespace
} // namespace emotionize::test
