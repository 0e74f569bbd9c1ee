// Motion-quality breaches through the real executable: a warning naming output, animation, joint
// and time, recorded in the report; with --quality-errors an error that fails the input (exit 2)
// with nothing of it written, while other inputs are still converted. The breach is made on
// purpose and independently of the modifiers' quality: without the constraint pass, a faster
// walk's planted feet slide (the constraint pass is what keeps them).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

class QualityCliTest : public ScratchTest {
protected:
  [[nodiscard]] std::string walk() const { return quoted(sourceDir() / "samples/walk.bvh"); }
  [[nodiscard]] std::string out() const { return " -o " + quoted(scratch_ / "out"); }
};

TEST_F(QualityCliTest, ABreachIsAWarningNamingOutputJointAndTime) {
  const CliResult result = run(walk() + out() + " -e angry --no-constraints");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("walk.angry.glb: walk: motion quality: "), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("Foot: planted foot slides "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(" s"), std::string::npos) << result.err;
  EXPECT_EQ(fileNames(scratch_ / "out"),
            (std::vector<std::string>{"walk.angry.glb", "walk.report.json"}));
  const auto report = nlohmann::json::parse(readText(scratch_ / "out" / "walk.report.json"));
  const auto& breaches = report["animations"][0]["emotions"]["angry"]["quality"]["breaches"];
  bool slide = false;
  for (const auto& breach : breaches) {
    slide = slide || (breach["check"] == "slide" && breach["value"].get<double>() > 0.005);
  }
  EXPECT_TRUE(slide) << breaches.dump(2);
}

TEST_F(QualityCliTest, QualityErrorsFailTheInputAndWriteNothingOfIt) {
  const CliResult result = run(walk() + " " + quoted(sourceDir() / "samples/wave.gltf") + out() +
                               " -e angry --no-constraints --quality-errors");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("motion quality (--quality-errors): "), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("walk.angry.glb: walk"), std::string::npos) << result.err;
  for (const std::string& name : fileNames(scratch_ / "out")) {
    EXPECT_NE(name.rfind("walk.", 0), 0U) << name << " written although the input failed";
  }
}

TEST_F(QualityCliTest, TheNeutralVariantPassesWithQualityErrors) {
  const CliResult result = run(walk() + out() + " -e neutral --no-constraints --quality-errors");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find("motion quality"), std::string::npos) << result.err;
  EXPECT_EQ(fileNames(scratch_ / "out"),
            (std::vector<std::string>{"walk.neutral.glb", "walk.report.json"}));
}

TEST_F(QualityCliTest, HelpDocumentsTheFlag) {
  const CliResult result = run("--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("--quality-errors"), std::string::npos) << result.out;
}

// emotionize tracks: one CSV row per frame and mapped role, model space.
TEST_F(QualityCliTest, TracksWritesTheMappedJointsPositions) {
  const CliResult result = run("tracks " + walk());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out.rfind("frame,time_s,role,x,y,z\n0,0.000000,hips,", 0), 0U)
      << result.out.substr(0, 200);
  EXPECT_NE(result.out.find("\n1,0.033333,leftFoot,"), std::string::npos);
  const CliResult missing = run("tracks " + walk() + " --clip nope");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no animation named 'nope'"), std::string::npos) << missing.err;
}

} // namespace
} // namespace emotionize::test
