// A character file's "*" entry and an animation's own entry combine field by field, and
// `segment` and the conversion use the same combined settings (one merge,
// mapping/character_file.hpp settingsFor).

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

class CharacterSettings : public test::ScratchTest {};

TEST_F(CharacterSettings, SegmentAndConversionCombineStarAndOwnEntryAlike) {
  const fs::path walk = test::sourceDir() / "samples/walk.bvh";
  const fs::path character = scratch_ / "actor.json";
  // "*" chooses the head and a target on the right hand; walk's own entry sets the boundaries.
  std::ofstream(character) << R"({"animations": {
      "*": {"main_effector": "head",
            "effector_targets": [{"effector": "rightHand", "source_time_s": 0.6}]},
      "walk": {"period_boundaries_s": [0.5, 1.0]}}})";
  const test::CliResult segmented =
      run("segment " + quoted(walk) + " --character " + quoted(character) + " -o " +
          quoted(scratch_ / "segment.json"));
  ASSERT_EQ(segmented.exit_code, 0) << segmented.err;
  const test::CliResult converted = run(quoted(walk) + " --emotion sad --character " +
                                        quoted(character) + " -o " + quoted(scratch_ / "out"));
  ASSERT_EQ(converted.exit_code, 0) << converted.err;

  const nlohmann::json segment =
      nlohmann::json::parse(test::readText(scratch_ / "segment.json"))["animations"][0];
  const nlohmann::json conversion =
      nlohmann::json::parse(test::readText(scratch_ / "out/walk.report.json"))["animations"][0];
  EXPECT_EQ(segment["main_effector"]["role"], "head");
  ASSERT_EQ(segment["periods"].size(), 3U);
  EXPECT_NEAR(segment["periods"][1]["start_s"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(segment["periods"][2]["start_s"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(conversion["main_effector"], segment["main_effector"]);
  EXPECT_EQ(conversion["periods"], segment["periods"]);
  EXPECT_EQ(conversion["foot_contacts"], segment["foot_contacts"]);
  const nlohmann::json& targets = conversion["emotions"]["sad"]["constraints"]["effector_targets"];
  ASSERT_EQ(targets.size(), 1U) << "the target of \"*\" is held on walk too";
  EXPECT_EQ(targets[0]["effector"], "rightHand");
  EXPECT_FALSE(targets[0].contains("skipped")) << targets[0];
}

TEST_F(CharacterSettings, MapWinsOverTheCharacterFilesMappingInEveryCommand) {
  const fs::path walk = test::sourceDir() / "samples/walk.bvh";
  const fs::path character = scratch_ / "actor.json";
  std::ofstream(character) << R"({"mapping": {"head": "NoSuchJoint"}})";
  const fs::path map = scratch_ / "rig.json";
  std::ofstream(map) << R"({"hips": "Hips"})";
  const std::string withCharacter = " --character " + quoted(character);
  const std::vector<std::string> commands = {
      "map " + quoted(walk), "segment " + quoted(walk) + " -o " + quoted(scratch_ / "r.json"),
      quoted(walk) + " --emotion sad -n -o " + quoted(scratch_ / "out")};
  for (const std::string& command : commands) {
    const test::CliResult alone = run(command + withCharacter);
    EXPECT_NE(alone.exit_code, 0) << command << ": the character file's mapping is applied";
    EXPECT_NE(alone.err.find("NoSuchJoint"), std::string::npos) << command << "\n" << alone.err;
    const test::CliResult both = run(command + withCharacter + " --map " + quoted(map));
    EXPECT_EQ(both.exit_code, 0) << command << ": --map wins\n" << both.err;
  }
}

} // namespace
} // namespace emotionize
