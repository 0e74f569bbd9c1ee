// emotionize segment: the report file, the printed table, the overrides and the error paths.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::quoted;

const char* const kWalk = "bandai-namco/calibration/dataset-1_walk_normal_001.bvh";

class SegmentCommand : public test::ScratchTest {
protected:
  // A copy of the shared walk in the scratch folder, so the default report lands there.
  fs::path copyWalk() {
    const fs::path copy = scratch_ / "walk.bvh";
    fs::copy_file(test::sharedData(kWalk), copy);
    return copy;
  }
};

TEST_F(SegmentCommand, WritesTheReportNextToTheInputAndPrintsTheTable) {
  EMOTIONIZE_REQUIRE_SHARED(kWalk);
  const fs::path walk = copyWalk();
  const test::CliResult r = run("segment " + quoted(walk));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("main effector leftFoot (Foot_L)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("outgoing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("contact side"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("action: locomotion (hips travel 8.08 m, 12 contact alternations)"),
            std::string::npos)
      << r.out;
  const fs::path report = scratch_ / "walk.report.json";
  ASSERT_TRUE(fs::exists(report));
  const nlohmann::json json = nlohmann::json::parse(test::readText(report));
  EXPECT_EQ(json["schema"], "emotionize-report/1");
  EXPECT_EQ(json["animations"][0]["foot_contacts"].size(), 13U);
  EXPECT_EQ(json["animations"][0]["action"]["class"], "locomotion");
  EXPECT_EQ(test::fileNames(scratch_), (std::vector<std::string>{"walk.bvh", "walk.report.json"}))
      << "no temporary file is left behind";
}

TEST_F(SegmentCommand, CharacterFileOverridesEffectorAndBoundaries) {
  EMOTIONIZE_REQUIRE_SHARED(kWalk);
  const fs::path walk = copyWalk();
  const fs::path character = scratch_ / "actor.json";
  std::ofstream(character) << R"({"animations": {"*": {"main_effector": "head"},
                           "walk": {"period_boundaries_s": [1.0, 2.0]}}})";
  const fs::path report = scratch_ / "out" / "r.json";
  fs::create_directories(report.parent_path());
  const test::CliResult r = run("segment " + quoted(walk) + " --character " + quoted(character) +
                                " -o " + quoted(report));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json json = nlohmann::json::parse(test::readText(report));
  const nlohmann::json& animation = json["animations"][0];
  EXPECT_EQ(animation["main_effector"]["role"], "head");
  ASSERT_EQ(animation["periods"].size(), 3U);
  EXPECT_EQ(animation["periods"][0]["end_frame"], 30);
  EXPECT_EQ(animation["periods"][1]["end_frame"], 60);
}

TEST_F(SegmentCommand, MissingInputIsAnInputFailure) {
  const test::CliResult r = run("segment " + quoted(scratch_ / "absent.bvh"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent.bvh"), std::string::npos) << r.err;
  EXPECT_TRUE(test::fileNames(scratch_).empty());
}

TEST_F(SegmentCommand, BadMapFileIsAUsageError) {
  EMOTIONIZE_REQUIRE_SHARED(kWalk);
  const fs::path walk = copyWalk();
  const fs::path map = scratch_ / "map.json";
  std::ofstream(map) << R"({"leftHnd": "Hand_L"})";
  const test::CliResult r = run("segment " + quoted(walk) + " --map " + quoted(map));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/leftHnd"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch_ / "walk.report.json"));
}

TEST_F(SegmentCommand, UnwritableReportIsAnOutputFailure) {
  EMOTIONIZE_REQUIRE_SHARED(kWalk);
  const fs::path walk = copyWalk();
  const test::CliResult r =
      run("segment " + quoted(walk) + " -o " + quoted(scratch_ / "no" / "such" / "r.json"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no/such"), std::string::npos) << r.err;
}

} // namespace
} // namespace emotionize
