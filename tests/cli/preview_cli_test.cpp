// --preview and `emotionize preview REPORT.json` on the samples and on one shared BVH and glTF:
// the picture decodes at its stated size with every panel drawn, the emotional rows differ from
// the source's, the `neutral` row is the source's pixel for pixel, and the report re-draws the
// same picture without converting.

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "preview/filmstrip_layout.hpp"
#include "support/png_image.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

class PreviewCli : public ScratchTest {
protected:
  // Converts `input` with neutral first, then the three shipped emotions, and checks the
  // picture; returns the folder of the outputs.
  void convertAndCheck(const fs::path& input, const std::string& extra = "") {
    const CliResult result =
        run(quoted(input) + " --emotion neutral,sad,angry,happy --preview -o " + quoted(scratch_) +
            " -q " + extra);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const std::string stem = input.stem().string();
    ASSERT_TRUE(fs::exists(scratch_ / (stem + ".preview.html")));
    checkPicture(scratch_ / (stem + ".preview.png"));
  }

  // `neutralTolerance`: pixels of a cell in which the `neutral` row may differ from the source's
  // (0 after a conversion; a re-drawn picture reads the variants back from their files, whose
  // floats and rounded report times move a few anti-aliased pixels).
  static void checkPicture(const fs::path& png, int neutralTolerance = 0) {
    SCOPED_TRACE(png.string());
    const PngImage image(png);
    ASSERT_TRUE(image.ok()) << png;
    const int rows = 5; // the input, neutral, sad, angry, happy
    const FilmstripLayout layout = filmstripLayout(rows);
    ASSERT_EQ(image.width(), layout.width);
    ASSERT_EQ(image.height(), layout.height);
    EXPECT_GT(image.inkedPixels(layout.title), 500);
    EXPECT_GT(image.inkedPixels(layout.speed_plot), 2000);
    EXPECT_GT(image.inkedPixels(layout.caption), 2000);
    for (int r = 0; r < rows; ++r) {
      EXPECT_GT(image.inkedPixels(layout.band(r)), 500) << "band " << r;
      for (int c = 0; c < kMatchedMoments; ++c) {
        EXPECT_GT(image.inkedPixels(layout.cell(r, c)), 300) << "cell " << r << "," << c;
      }
    }
    for (int c = 0; c < kMatchedMoments; ++c) {
      EXPECT_LE(image.differingPixels(layout.cell(0, c), layout.cell(1, c)), neutralTolerance)
          << "neutral, column " << c;
      for (int r = 2; r < rows; ++r) {
        EXPECT_GT(image.differingPixels(layout.cell(0, c), layout.cell(r, c)), 50)
            << "row " << r << ", column " << c;
      }
    }
  }

  // `emotionize preview` writes the picture again from the report alone: the input's row and
  // band are the conversion's but for a few anti-aliased pixels (at most 100 in a cell of about
  // 175 x 220: the one scale of all rows comes from the variants too, read back from files).
  void redrawAndCheck(const std::string& stem, const std::string& extra = "") {
    const fs::path png = scratch_ / (stem + ".preview.png");
    const fs::path html = scratch_ / (stem + ".preview.html");
    const PngImage converted(png);
    ASSERT_TRUE(converted.ok()) << png;
    fs::remove(png);
    fs::remove(html);
    const CliResult result =
        run("preview " + quoted(scratch_ / (stem + ".report.json")) + " " + extra);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    ASSERT_TRUE(fs::exists(html));
    checkPicture(png, 20);
    const PngImage redrawn(png);
    ASSERT_TRUE(redrawn.ok()) << png;
    const FilmstripLayout layout = filmstripLayout(5);
    for (int c = 0; c < kMatchedMoments; ++c) {
      EXPECT_LE(redrawn.differingPixels(layout.cell(0, c), converted), 100)
          << "input, column " << c;
    }
    EXPECT_LE(redrawn.differingPixels(layout.band(0), converted), 100) << "input's band";
  }
};

TEST_F(PreviewCli, SampleWalk) {
  convertAndCheck(sourceDir() / "samples" / "walk.bvh");
  redrawAndCheck("walk");
}

TEST_F(PreviewCli, SampleWave) {
  convertAndCheck(sourceDir() / "samples" / "wave.gltf");
  redrawAndCheck("wave");
}

TEST_F(PreviewCli, SharedBandaiWalk) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  convertAndCheck(sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh"));
  redrawAndCheck("dataset-1_walk_normal_001");
}

TEST_F(PreviewCli, SharedRobotExpressiveChosenClip) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  // Keyed sparser than 30 fps: the conversion and the re-draw both resample it
  // (modify/dense_clip.hpp), so the re-draw's input row is the conversion's.
  convertAndCheck(sharedData("gltf/RobotExpressive/RobotExpressive.glb"), "--preview-clip Walking");
  redrawAndCheck("RobotExpressive", "--preview-clip Walking");
}

// The README shows the sample walk's picture (made by scripts/update-preview-picture, committed)
// and says how to open the player: the picture decodes at the size of an input and three
// emotions, and its input row is today's drawing of the walk (a few pixels aside).
TEST_F(PreviewCli, ReadmeShowsTheSampleWalksPictureAndHowToOpenThePlayer) {
  const std::string readme = readText(sourceDir() / "README.md");
  EXPECT_NE(readme.find("![Preview of samples/walk.bvh](docs/preview-walk.png)"),
            std::string::npos);
  EXPECT_NE(readme.find("chromium out/walk.preview.html"), std::string::npos);
  const PngImage committed(sourceDir() / "docs" / "preview-walk.png");
  ASSERT_TRUE(committed.ok());
  const FilmstripLayout layout = filmstripLayout(4);
  ASSERT_EQ(committed.width(), layout.width);
  ASSERT_EQ(committed.height(), layout.height);
  const CliResult result = run(quoted(sourceDir() / "samples" / "walk.bvh") +
                               " --emotion sad,angry,happy --preview -q -o " + quoted(scratch_));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const PngImage fresh(scratch_ / "walk.preview.png");
  ASSERT_TRUE(fresh.ok());
  for (int c = 0; c < kMatchedMoments; ++c) {
    EXPECT_LE(fresh.differingPixels(layout.cell(0, c), committed), 100)
        << "column " << c << ": run scripts/update-preview-picture";
  }
}

TEST_F(PreviewCli, UnknownClipFailsTheInputAndNamesTheAnimations) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  const CliResult result =
      run(quoted(sharedData("gltf/RobotExpressive/RobotExpressive.glb")) +
          " --emotion sad --preview --preview-clip Strut -o " + quoted(scratch_));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--preview-clip 'Strut': no animation of that name (the file has "
                            "'Dance', 'Death',"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(scratch_ / "RobotExpressive.preview.png"));
}

TEST_F(PreviewCli, WithoutPreviewNothingIsDrawn) {
  const CliResult result =
      run(quoted(sourceDir() / "samples" / "walk.bvh") + " --emotion sad -o " + quoted(scratch_));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(fileNames(scratch_), (std::vector<std::string>{"walk.report.json", "walk.sad.glb"}));
}

TEST_F(PreviewCli, RedrawNamesAMissingInput) {
  fs::copy_file(sourceDir() / "samples" / "walk.bvh", scratch_ / "walk.bvh");
  ASSERT_EQ(run(quoted(scratch_ / "walk.bvh") + " --emotion sad -o " + quoted(scratch_ / "out"))
                .exit_code,
            0);
  fs::remove(scratch_ / "walk.bvh");
  const CliResult result = run("preview " + quoted(scratch_ / "out" / "walk.report.json"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/input/path: '" + (scratch_ / "walk.bvh").string() + "' not found"),
            std::string::npos)
      << result.err;
}

} // namespace
} // namespace emotionize::test
