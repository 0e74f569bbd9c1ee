// emotionize map: the printed table, --write-json / --map round trip, and the error paths.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

using test::quoted;

const char* const kPirouette = "bvh/three-js/pirouette.bvh";

class MapCommand : public test::ScratchTest {};

TEST_F(MapCommand, PrintsRoleJointAndHowFound) {
  EMOTIONIZE_REQUIRE_SHARED(kPirouette);
  const test::CliResult r = run("map " + quoted(test::sharedData(kPirouette)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("role           joint                            found by   category"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("leftUpperArm   lShldr                           name       B"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("height 1.5"), std::string::npos) << r.out;
}

TEST_F(MapCommand, WrittenJsonReadsBackWithMap) {
  EMOTIONIZE_REQUIRE_SHARED(kPirouette);
  const std::filesystem::path json = scratch_ / "pirouette.map.json";
  const test::CliResult written =
      run("map " + quoted(test::sharedData(kPirouette)) + " --write-json " + quoted(json));
  ASSERT_EQ(written.exit_code, 0) << written.err;
  nlohmann::json mapping = nlohmann::json::parse(test::readText(json));
  EXPECT_EQ(mapping["leftUpperArm"], "lShldr");
  EXPECT_EQ(mapping["rightFoot"], "rFoot");
  mapping["leftHand"] = "lIndex1";
  std::ofstream(json) << mapping.dump(2);
  const test::CliResult r =
      run("map " + quoted(test::sharedData(kPirouette)) + " --map " + quoted(json));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("leftHand       lIndex1                          user       A"),
            std::string::npos)
      << r.out;
}

TEST_F(MapCommand, UnknownRoleInMapFileIsAUsageError) {
  EMOTIONIZE_REQUIRE_SHARED(kPirouette);
  const std::filesystem::path json = scratch_ / "bad.json";
  std::ofstream(json) << R"({"leftHnd": "lHand"})";
  const test::CliResult r =
      run("map " + quoted(test::sharedData(kPirouette)) + " --map " + quoted(json));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(json.string() + ": /leftHnd: unknown role; expected one of hips"),
            std::string::npos)
      << r.err;
}

TEST_F(MapCommand, UnknownJointInMapFileNamesTheKey) {
  EMOTIONIZE_REQUIRE_SHARED(kPirouette);
  const std::filesystem::path json = scratch_ / "bad.json";
  std::ofstream(json) << R"({"leftHand": "lPaw"})";
  const test::CliResult r =
      run("map " + quoted(test::sharedData(kPirouette)) + " --map " + quoted(json));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(json.string() + ": /leftHand: no joint named 'lPaw' in clip 'pirouette'"),
            std::string::npos)
      << r.err;
}

TEST_F(MapCommand, QuadrupedIsRefused) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/Fox/Fox.glb");
  const test::CliResult r = run("map " + quoted(test::sharedData("gltf/Fox/Fox.glb")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("Fox.glb: Survey: not a humanoid rig: the spine ('b_Hip_01' to "
                       "'b_Head_05')"),
            std::string::npos)
      << r.err;
}

TEST_F(MapCommand, ClipByNameAndUnknownClip) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  const std::string input = quoted(test::sharedData("gltf/RobotExpressive/RobotExpressive.glb"));
  const test::CliResult ok = run("map " + input + " --clip Wave");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("leftHand       Palm2.L"), std::string::npos) << ok.out;
  const test::CliResult bad = run("map " + input + " --clip Nope");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no animation named 'Nope' (animations: 'Dance', 'Death'"),
            std::string::npos)
      << bad.err;
}

} // namespace
} // namespace emotionize
