#include <gtest/gtest.h>

#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

using test::sharedData;
using test::testData;

// A copy of a test file under another name, removed when the test ends.
class RenamedCopy {
public:
  RenamedCopy(const std::filesystem::path& source, const std::string& name)
      : path_(std::filesystem::temp_directory_path() / name) {
    std::filesystem::copy_file(source, path_, std::filesystem::copy_options::overwrite_existing);
  }
  ~RenamedCopy() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  RenamedCopy(const RenamedCopy&) = delete;
  RenamedCopy& operator=(const RenamedCopy&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

TEST(MotionReader, BvhExtensionGoesToTheBvhReader) {
  const Result<MotionFile> file = readMotionFile(testData("bvh/rotation_order.bvh"), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->format, MotionFormat::bvh);
  ASSERT_EQ(file->clips.size(), 1U);
  EXPECT_EQ(file->clips[0].name, "rotation_order");
}

TEST(MotionReader, ExtensionIsCaseInsensitive) {
  const RenamedCopy copy(testData("bvh/rotation_order.bvh"), "emotionize_motion_reader_UPPER.BVH");
  const Result<MotionFile> file = readMotionFile(copy.path(), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->format, MotionFormat::bvh);
  EXPECT_EQ(file->clips[0].name, "emotionize_motion_reader_UPPER");
}

TEST(MotionReader, BvhOptionsReachTheBvhReader) {
  ReadOptions options;
  options.bvh.scale_to_metres = 1.0;
  const Result<MotionFile> file = readMotionFile(testData("bvh/rotation_order.bvh"), options);
  ASSERT_TRUE(file.ok()) << file.error().message();
  // OFFSET 0 100 0 kept as 100 m instead of the detected centimetres.
  EXPECT_FLOAT_EQ(file->clips[0].skeleton.rest[1].translation.y, 100.0F);
}

TEST(MotionReader, BvhErrorsPassThrough) {
  const std::filesystem::path path = testData("bvh/unknown_channel.bvh");
  const Result<MotionFile> file = readMotionFile(path, {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().where, path.string() + ":9:34");
}

TEST(MotionReader, UnknownExtensionIsAnError) {
  const Result<MotionFile> file = readMotionFile("walk.obj", {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(),
            "walk.obj: expected a .bvh, .gltf, .glb, .fbx or .dae file, found '.obj'");
  const Result<MotionFile> bare = readMotionFile("dir/walk", {});
  ASSERT_FALSE(bare.ok());
  EXPECT_EQ(bare.error().message(),
            "dir/walk: expected a .bvh, .gltf, .glb, .fbx or .dae file, found no extension");
}

TEST(MotionReader, FbxAndDaeGoToTheFbxReader) {
  for (const char* name : {"fbx/ascii_walk.fbx", "fbx/walk_m_zup.dae"}) {
    const Result<MotionFile> file = readMotionFile(testData(name), {});
    ASSERT_TRUE(file.ok()) << file.error().message();
    EXPECT_EQ(file->format,
              std::string(name).ends_with(".fbx") ? MotionFormat::fbx : MotionFormat::collada);
  }
}

TEST(MotionReader, GltfAndGlbGoToTheGltfReader) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  EMOTIONIZE_REQUIRE_SHARED("gltf/Fox/Fox.glb");
  const Result<MotionFile> gltf = readMotionFile(sharedData("gltf/CesiumMan/CesiumMan.gltf"), {});
  ASSERT_TRUE(gltf.ok()) << gltf.error().message();
  EXPECT_EQ(gltf->format, MotionFormat::gltf);
  EXPECT_NE(gltf->gltf, nullptr);
  EXPECT_FALSE(gltf->clips.empty());
  const Result<MotionFile> glb = readMotionFile(sharedData("gltf/Fox/Fox.glb"), {});
  ASSERT_TRUE(glb.ok()) << glb.error().message();
  EXPECT_EQ(glb->format, MotionFormat::glb);
  EXPECT_FALSE(glb->clips.empty());
}

} // namespace
} // namespace emotionize
