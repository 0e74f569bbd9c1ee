// The filmstrip picture and the player page on a humanoid built in code: size, panels drawn,
// rows that differ exactly where the motion differs, and the page's limits.

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "modify/synthetic_humanoid.hpp"
#include "preview/filmstrip.hpp"
#include "preview/filmstrip_layout.hpp"
#include "preview/player_page.hpp"
#include "preview/side_view.hpp"
#include "support/png_image.hpp"

namespace emotionize {
namespace {

PreviewRow rowOf(const std::string& name, const test::SyntheticHumanoid& h) {
  return {name, h.clip, h.mapping, identityWarp(h.clip), h.segmentation, std::nullopt, {1, 2, 3}};
}

PreviewInput twoRows(const test::SyntheticHumanoid& source,
                     const test::SyntheticHumanoid& variant) {
  PreviewInput input;
  input.input_name = "synthetic.bvh";
  input.rows.push_back(rowOf(kSourceRowName, source));
  input.rows.push_back(rowOf("variant", variant));
  input.rows[1].change = MeasuredChange{1.5, 0.7, {1.2, 0.5, 1.0}, 10.0, 2.0};
  return input;
}

TEST(SideView, ProjectsOnForwardAndUpWithTheFarSideFirst) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  const SideViewPose pose = sideViewPose(h.clip, h.mapping, 0.0);
  EXPECT_NEAR(pose.hips.x, 0.0F, 1e-6F);  // forward is +Z, the hips stand at z = 0
  EXPECT_NEAR(pose.hips.y, 1.02F, 1e-5F); // 1 m + the 2 cm bob at frame 0
  EXPECT_EQ(pose.bones.size(), 21U);      // every mapped role below the hips hangs from one
  // The character's right is -X here; the viewer is on its left, so right bones come first.
  EXPECT_EQ(pose.bones.front().side, Side::right);
  EXPECT_EQ(pose.bones.back().side, Side::left);
  ASSERT_TRUE(pose.left_foot && pose.right_foot);
  EXPECT_NEAR(floorHeight(h.clip, h.mapping), 0.0F, 0.03F); // the toes swing through y = 0
}

TEST(Filmstrip, HasTheStatedSizeAndInkInEveryPanel) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  Result<std::vector<unsigned char>> png = drawFilmstrip(twoRows(h, h));
  ASSERT_TRUE(png) << png.error().message();
  const test::PngImage image(*png);
  ASSERT_TRUE(image.ok());
  const FilmstripLayout layout = filmstripLayout(2);
  EXPECT_EQ(image.width(), kFilmstripWidth);
  EXPECT_EQ(image.height(), layout.height);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < kMatchedMoments; ++c) {
      EXPECT_GT(image.inkedPixels(layout.cell(r, c)), 500) << r << "," << c;
    }
    EXPECT_GT(image.inkedPixels(layout.band(r)), 1000) << r;
  }
  EXPECT_GT(image.inkedPixels(layout.speed_plot), 2000);
  EXPECT_GT(image.inkedPixels(layout.title), 500);
  EXPECT_GT(image.inkedPixels(layout.caption), 1000);
}

TEST(Filmstrip, RowsAreIdenticalForTheSameMotionAndDifferForAnother) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid(20.0F);
  const FilmstripLayout layout = filmstripLayout(2);
  Result<std::vector<unsigned char>> same = drawFilmstrip(twoRows(h, h));
  Result<std::vector<unsigned char>> wider =
      drawFilmstrip(twoRows(h, test::syntheticHumanoid(40.0F)));
  ASSERT_TRUE(same && wider);
  const test::PngImage sameImage(*same);
  const test::PngImage widerImage(*wider);
  for (int c = 0; c < kMatchedMoments; ++c) {
    EXPECT_EQ(sameImage.differingPixels(layout.cell(0, c), layout.cell(1, c)), 0) << c;
    EXPECT_GT(widerImage.differingPixels(layout.cell(0, c), layout.cell(1, c)), 50) << c;
  }
}

TEST(Filmstrip, ASlowerRowShowsTheSamePhaseLater) {
  // The variant is the source played at half speed: its warp shows source frame k / 2 at
  // output frame k, so every column shows the same pose as the source's.
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  PreviewInput input = twoRows(h, h);
  PreviewRow& slow = input.rows[1];
  slow.warp.source_frame.clear();
  slow.clip.resizeFrames(121);
  for (int k = 0; k <= 120; ++k) {
    slow.warp.source_frame.push_back(k / 2.0);
    std::vector<Transform> pose;
    sampleLocalPose(h.clip, k / 2.0, pose);
    std::copy(pose.begin(), pose.end(), slow.clip.frames.begin() + k * h.clip.jointCount());
  }
  Result<std::vector<unsigned char>> png = drawFilmstrip(input);
  ASSERT_TRUE(png);
  const test::PngImage image(*png);
  const FilmstripLayout layout = filmstripLayout(2);
  for (int c = 0; c < kMatchedMoments; ++c) {
    // The same figure; only the output-time label under it differs.
    PixelRect source = layout.cell(0, c);
    PixelRect variant = layout.cell(1, c);
    source.height -= 24;
    variant.height -= 24;
    EXPECT_LT(image.differingPixels(source, variant), 40) << c;
  }
}

TEST(PlayerPage, EmbedsThreeAndEveryRowAndEscapesNames) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  PreviewInput input = twoRows(h, h);
  input.input_name = "a</script><b>.bvh";
  Result<std::string> page = buildPlayerPage(input);
  ASSERT_TRUE(page) << page.error().message();
  EXPECT_NE(page->find("id=\"module:three.module.js\""), std::string::npos);
  EXPECT_NE(page->find("id=\"module:GLTFLoader.js\""), std::string::npos);
  EXPECT_NE(page->find("data-state=\"loading\""), std::string::npos);
  EXPECT_NE(page->find("a&lt;/script&gt;&lt;b&gt;.bvh"), std::string::npos);
  EXPECT_NE(page->find("a<\\/script><b>.bvh"), std::string::npos); // in the JSON data
  EXPECT_EQ(page->find("a</script>"), std::string::npos);
  EXPECT_NE(page->find("\"gltf\":\"AQID\""), std::string::npos); // bytes 1 2 3 in base64
}

TEST(PlayerPage, RefusesRowsAboveTheStatedSize) {
  const test::SyntheticHumanoid h = test::syntheticHumanoid();
  PreviewInput input = twoRows(h, h);
  input.rows[1].gltf.assign(kMaxPlayerGltfBytes, 0);
  Result<std::string> page = buildPlayerPage(input);
  ASSERT_FALSE(page);
  EXPECT_NE(page.error().message().find("above the player's limit of 64.0 MiB"), std::string::npos)
      << page.error().message();
}

} // namespace
} // namespace emotionize
