// The FBX/Collada reader on the files of tests/data/fbx (scripts/make-fbx-test-files.py): what it
// reads and tells (units, axes, frame rate, clip names, the skeleton without Assimp's helper
// nodes, the mesh document), and the broken-file corpus, one defect per file with its exact
// message. (Conversion end to end against the originals: tests/cli/fbx_conversion_test.cpp.)

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/fbx_container.hpp"
#include "io/fbx_reader.hpp"
#include "io/gltf_source.hpp"
#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

fs::path fbxData(const std::string& name) {
  return test::sourceDir() / "tests/data/fbx" / name;
}

bool hasNote(const MotionFile& file, const std::string& text) {
  return std::any_of(file.notes.begin(), file.notes.end(),
                     [&](const std::string& note) { return note.find(text) != std::string::npos; });
}

std::string allNotes(const MotionFile& file) {
  std::string out;
  for (const std::string& note : file.notes) {
    out += note + "\n";
  }
  return out;
}

TEST(FbxReader, CentimetresZUpAreScaledAndTurnedAndSaySo) {
  const Result<MotionFile> file = readMotionFile(fbxData("walk_cm_zup.fbx"), ReadOptions{});
  ASSERT_TRUE(file) << file.error().message();
  EXPECT_EQ(file->format, MotionFormat::fbx);
  EXPECT_TRUE(hasNote(*file, "binary FBX version 7400")) << allNotes(*file);
  EXPECT_TRUE(hasNote(*file, "UnitScaleFactor 1 (1 unit = 1 cm), scaled by 0.01 to metres; up "
                             "axis +Z, front -Y, coord +X turned to +Y up"))
      << allNotes(*file);
  ASSERT_EQ(file->clips.size(), 1U);
  const Clip& clip = file->clips.front();
  EXPECT_EQ(clip.fps, 30.0);
  EXPECT_EQ(clip.frameCount(), 61);
  EXPECT_TRUE(hasNote(*file, "sampled at the file's time mode, 30 fps")) << allNotes(*file);
  // Metres, +Y up: the hips stand about 0.93 m above the ground at the first frame.
  const int hips = clip.skeleton.find("Hips");
  ASSERT_GE(hips, 0);
  Transform model = clip.local(0, hips);
  for (int p = clip.skeleton.parents[hips]; p >= 0; p = clip.skeleton.parents[p]) {
    model = clip.local(0, p) * model;
  }
  EXPECT_NEAR(model.translation.y, 0.928, 1e-3);
}

TEST(FbxReader, SkeletonHasTheRigsOwnJointsWithoutAssimpHelpers) {
  const Result<MotionFile> file = readMotionFile(fbxData("wave_m_yup.fbx"), ReadOptions{});
  ASSERT_TRUE(file) << file.error().message();
  const Skeleton& skeleton = file->clips.front().skeleton;
  for (const std::string& name : skeleton.names) {
    EXPECT_EQ(name.find("$AssimpFbx$"), std::string::npos) << name;
  }
  for (const char* name : {"hips", "upper_arm.L", "forearm.R", "toe.R"}) {
    EXPECT_GE(skeleton.find(name), 0) << name;
  }
  EXPECT_EQ(skeleton.find("body"), -1) << "the skinned mesh's node is no joint";
}

TEST(FbxReader, SkinnedMeshBecomesAGltfDocumentAndABareSkeletonDoesNot) {
  const Result<MotionFile> wave = readMotionFile(fbxData("wave_cm_zup.fbx"), ReadOptions{});
  ASSERT_TRUE(wave) << wave.error().message();
  ASSERT_NE(wave->gltf, nullptr);
  const tinygltf::Model& model = wave->gltf->model;
  EXPECT_EQ(model.meshes.size(), 1U);
  EXPECT_EQ(model.skins.size(), 1U);
  EXPECT_EQ(model.materials.size(), 1U);
  EXPECT_EQ(model.materials[0].name, "clay");
  EXPECT_EQ(wave->gltf->joint_node.size(), static_cast<size_t>(wave->clips[0].jointCount()));

  const Result<MotionFile> walk = readMotionFile(fbxData("walk_m_yup.fbx"), ReadOptions{});
  ASSERT_TRUE(walk) << walk.error().message();
  EXPECT_EQ(walk->gltf, nullptr);
  EXPECT_TRUE(hasNote(*walk, "the file has no mesh to carry; the procedural body is drawn"))
      << allNotes(*walk);
}

TEST(FbxReader, EmbeddedBaseColourTextureIsCarried) {
  const Result<MotionFile> file = readMotionFile(fbxData("wave_textured.fbx"), ReadOptions{});
  ASSERT_TRUE(file) << file.error().message();
  ASSERT_NE(file->gltf, nullptr);
  const tinygltf::Model& model = file->gltf->model;
  ASSERT_EQ(model.materials.size(), 1U);
  ASSERT_EQ(model.images.size(), 1U);
  EXPECT_EQ(model.images[0].mimeType, "image/png");
  EXPECT_TRUE(model.images[0].as_is);
  EXPECT_EQ(std::string(model.images[0].image.begin(), model.images[0].image.begin() + 4),
            "\x89PNG");
  EXPECT_EQ(model.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
  EXPECT_EQ(model.meshes.at(0).primitives.at(0).attributes.count("TEXCOORD_0"), 1U);
}

TEST(FbxReader, AsciiFbxKeepsItsStackName) {
  const Result<MotionFile> file = readMotionFile(fbxData("ascii_walk.fbx"), ReadOptions{});
  ASSERT_TRUE(file) << file.error().message();
  EXPECT_TRUE(hasNote(*file, "ASCII FBX version 7400")) << allNotes(*file);
  ASSERT_EQ(file->clips.size(), 1U);
  EXPECT_EQ(file->clips[0].name, "walk");
  EXPECT_EQ(file->clips[0].frameCount(), 61);
}

TEST(FbxReader, ColladaTakesUnitsAndAxesFromTheSceneRoot) {
  const Result<MotionFile> file = readMotionFile(fbxData("walk_m_zup.dae"), ReadOptions{});
  ASSERT_TRUE(file) << file.error().message();
  EXPECT_EQ(file->format, MotionFormat::collada);
  EXPECT_TRUE(hasNote(*file, "scaled by 1 to metres, rotated so that (0, 5.96046e-08, 1) of "
                             "the file is up"))
      << allNotes(*file);
  EXPECT_TRUE(hasNote(*file, "sampled at 30 fps, every key kept exactly")) << allNotes(*file);
  EXPECT_EQ(file->clips.at(0).frameCount(), 61);
}

// The broken corpus: each file's exact message (after "<path>: ").
struct BrokenCase {
  const char* file;
  const char* message;
};

class FbxBrokenFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(FbxBrokenFile, IsRefusedWithItsMessage) {
  const fs::path path = fbxData(std::string("broken/") + GetParam().file);
  const Result<MotionFile> file = readMotionFile(path, ReadOptions{});
  ASSERT_FALSE(file);
  EXPECT_EQ(file.error().message(), path.string() + ": " + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, FbxBrokenFile,
    ::testing::Values(
        BrokenCase{"truncated.fbx",
                   "byte 1982: a node name runs past the end of the file (truncated?)"},
        BrokenCase{"wrong_magic.fbx",
                   "byte 0: expected the binary FBX header \"Kaydara FBX Binary  \\0\\x1a\\0\" "
                   "and a version (27 bytes)"},
        BrokenCase{"huge_property_count.fbx",
                   "byte 27: node 'FBXHeaderExtension' claims 4294967280 properties in 5 bytes"},
        BrokenCase{"fbx61.fbx", "FBX version 6100 (FBX 6.1) is not supported; FBX 7.0 to 7.7 "
                                "files are (re-export as FBX 7.x)"},
        BrokenCase{"no_skeleton.fbx", "no skeleton: the scene has no nodes below its root"},
        BrokenCase{"no_animation.fbx", "no animation: the file has no animation stack"}),
    [](const auto& param) {
      std::string name = fs::path(param.param.file).stem().string();
      std::replace(name.begin(), name.end(), '.', '_');
      return name;
    });

// A compressed key or vertex array that does not inflate (found by fuzz/fuzz_fbx.cpp: five
// shuffled bytes inside one) fails the file, where Assimp would otherwise drop the object it
// belongs to and the file would convert without it. Made here from a Blender export: the first
// zlib-encoded array property ('f', 'd', 'i' or 'l', encoding 1, a zlib header) gets its
// deflate data overwritten in the middle.
TEST(FbxReader, DamagedCompressedArrayFailsTheFile) {
  const fs::path source = fbxData("wave_m_yup.fbx");
  std::ifstream in(source, std::ios::binary);
  std::vector<unsigned char> bytes(std::istreambuf_iterator<char>(in), {});
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(at), 4,
                reinterpret_cast<unsigned char*>(&v));
    return v;
  };
  std::size_t damaged = 0;
  for (std::size_t i = 27; i + 14 < bytes.size() && damaged == 0; ++i) {
    const bool arrayType = bytes[i] == 'f' || bytes[i] == 'd' || bytes[i] == 'i' || bytes[i] == 'l';
    if (arrayType && u32(i + 5) == 1 && bytes[i + 13] == 0x78 && u32(i + 9) > 64 &&
        i + 13 + u32(i + 9) <= bytes.size()) {
      const std::size_t middle = i + 13 + u32(i + 9) / 2;
      for (std::size_t b = middle; b < middle + 8; ++b) {
        bytes[b] = static_cast<unsigned char>(bytes[b] ^ 0x5A);
      }
      damaged = middle;
    }
  }
  ASSERT_NE(damaged, 0U) << "no compressed array in " << source;
  const fs::path path = fs::temp_directory_path() / "emotionize-damaged-array.fbx";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  const Result<MotionFile> file = readMotionFile(path, ReadOptions{});
  fs::remove(path);
  ASSERT_FALSE(file) << "damaged at byte " << damaged;
  EXPECT_EQ(file.error().message().rfind(path.string() + ": Assimp could not read the file: ", 0),
            0U)
      << file.error().message();
}

// Container checks that need no file: a record ending past the file, text that is no FBX.
TEST(FbxContainer, RecordEndingPastTheFileIsTruncation) {
  std::string bytes("Kaydara FBX Binary  \0\x1a\0", 23);
  const std::uint32_t version = 7400;
  bytes.append(reinterpret_cast<const char*>(&version), 4);
  const std::uint32_t header[3] = {100000, 0, 0};
  bytes.append(reinterpret_cast<const char*>(header), sizeof header);
  bytes += '\x01';
  bytes += 'A';
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const Result<FbxContainer> checked = checkFbxContainer({data, bytes.size()}, "x.fbx");
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message(), "x.fbx: byte 27: node 'A' claims to end at byte 100000, "
                                       "past the end of the file (41 bytes; truncated?)");
}

TEST(FbxContainer, BinaryGarbageIsNoFbx) {
  const unsigned char bytes[] = {0x89, 'P', 'N', 'G', 0, 1, 2, 3};
  const Result<FbxContainer> checked = checkFbxContainer(bytes, "x.fbx");
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message(), "x.fbx: not an FBX file: expected the binary FBX header "
                                       "\"Kaydara FBX Binary\" or ASCII FBX text");
}

} // namespace
} // namespace emotionize
