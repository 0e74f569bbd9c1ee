// emotionize analyze --judge-set: the list's errors name the file and line, no output replaces
// an input, and the real changes go to the CSV (the sample walk against itself: all zero).

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::quoted;

class AnalyzeJudge : public test::ScratchTest {
protected:
  fs::path writeList(const std::string& text) {
    const fs::path list = scratch_ / "set.txt";
    std::ofstream(list) << text;
    return list;
  }
  std::string walk() const { return (test::sourceDir() / "samples/walk.bvh").string(); }
};

TEST_F(AnalyzeJudge, ALineWithoutThreeFieldsNamesTheFileAndLine) {
  const fs::path list = writeList("# emotion neutral emotional\nsad " + walk() + "\n");
  const test::CliResult r = run("analyze --judge-set " + quoted(list));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("set.txt:2: expected three fields: EMOTION NEUTRAL EMOTIONAL"),
            std::string::npos)
      << r.err;
}

TEST_F(AnalyzeJudge, RefusesToWriteTheTableOverTheList) {
  const fs::path list = writeList("sad " + walk() + " " + walk() + "\n");
  const test::CliResult r =
      run("analyze --judge-set " + quoted(list) + " --no-loco --judge-table " + quoted(list));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("would overwrite"), std::string::npos) << r.err;
  EXPECT_NE(test::readText(list).find("sad "), std::string::npos) << "the list is intact";
}

TEST_F(AnalyzeJudge, WritesEveryPairsRealChangeToTheCsv) {
  const fs::path list =
      writeList("sad " + walk() + " " + walk() + "\nangry " + walk() + " " + walk() + "\n");
  const fs::path csv = scratch_ / "changes.csv";
  const test::CliResult r =
      run("analyze --judge-set " + quoted(list) + " --no-loco --changes-csv " + quoted(csv));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = test::readText(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "emotion,content,tempo,range_A,range_B,range_C,head_pitch,trunk_flexion,"
            "shoulder_height,hand_distance,peakiness,speed_variation");
  EXPECT_NE(text.find("\nsad,walk,0,0,0,0,0,0,0,0,0,0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nangry,walk,0,0,0,0,0,0,0,0,0,0\n"), std::string::npos) << text;
}

} // namespace
} // namespace emotionize
