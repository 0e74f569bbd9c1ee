// The batch: the 40 neutral Bandai Namco clips plus three broken files, three emotions,
// two jobs. Every good clip gets its three variants and its report, the three failures are
// named in the summary, and the exit code is 2. It reads 40 real captures and writes 160
// files (about 2 s on the 2-core CI machine in a release build, far longer under sanitizers),
// so it is labelled "slow" (tests/CMakeLists.txt labels every *_slow_test): `ctest -LE slow`
// leaves it out.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

class NeutralBatchSlowTest : public ScratchTest {};

TEST_F(NeutralBatchSlowTest, FortyClipsThreeEmotionsThreeBrokenFiles) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/neutral-batch");
  fs::create_directories(scratch_ / "broken");
  // Distinct stems, so their (never written) outputs could not collide.
  fs::copy_file(testData("bvh/truncated.bvh"), scratch_ / "broken/broken1.bvh");
  fs::copy_file(testData("bvh/nan_value.bvh"), scratch_ / "broken/broken2.bvh");
  fs::copy_file(testData("gltf/broken/truncated.glb"), scratch_ / "broken/broken3.glb");

  const CliResult result =
      run(quoted(sharedData("bandai-namco/neutral-batch")) + " " + quoted(scratch_ / "broken") +
          " --emotion angry,sad,happy --jobs 2 -o " + quoted(scratch_ / "out"));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("summary: 40 converted, 3 failed, 0 skipped"), std::string::npos)
      << result.err;
  for (const char* name : {"broken1.bvh", "broken2.bvh", "broken3.glb"}) {
    EXPECT_NE(result.err.find("failed: " + (scratch_ / "broken" / name).string() + ": "),
              std::string::npos)
        << name << "\n"
        << result.err;
  }

  std::size_t variants = 0;
  std::size_t reports = 0;
  for (const auto& entry : fs::directory_iterator(sharedData("bandai-namco/neutral-batch"))) {
    if (entry.path().extension() != ".bvh") {
      continue;
    }
    const std::string stem = entry.path().stem().string();
    for (const char* emotion : {"angry", "sad", "happy"}) {
      const fs::path variant = scratch_ / "out" / (stem + "." + emotion + ".glb");
      EXPECT_TRUE(fs::is_regular_file(variant)) << variant;
      variants += fs::is_regular_file(variant) ? 1 : 0;
    }
    reports += fs::is_regular_file(scratch_ / "out" / (stem + ".report.json")) ? 1 : 0;
  }
  EXPECT_EQ(variants, 120U);
  EXPECT_EQ(reports, 40U);
  EXPECT_EQ(fileNames(scratch_ / "out", true).size(), 160U); // nothing else, no temporary file
}

} // namespace
} // namespace emotionize::test
