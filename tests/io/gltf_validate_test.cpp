// Broken glTF files, one defect each (tests/data/gltf/broken, written by
// scripts/make-gltf-test-files.py): each is refused with its exact message, naming the file and
// the JSON path, and none crashes the reader.

#include <cctype>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/gltf_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

struct BrokenFile {
  const char* name;
  const char* message;
};

class GltfBroken : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(GltfBroken, IsRefusedWithItsMessage) {
  const BrokenFile& broken = GetParam();
  const Result<MotionFile> file =
      readGltf(test::testData(std::string("gltf/broken/") + broken.name));
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), broken.message);
}

const BrokenFile kBrokenFiles[] = {
    {"bad_sampler_index.gltf", "bad_sampler_index.gltf: animations[0].channels[0].sampler: "
                               "sampler 5 does not exist (animations[0] has 1)"},
    {"bad_accessor_index.gltf", "bad_accessor_index.gltf: animations[0].samplers[0].output: "
                                "accessor 99 does not exist (the file has 2)"},
    {"bad_buffer_view_index.gltf", "bad_buffer_view_index.gltf: accessors[1].bufferView: buffer "
                                   "view 7 does not exist (the file has 2)"},
    {"output_count_mismatch.gltf",
     "output_count_mismatch.gltf: animations[0].samplers[0].output: accessor 1 has 2 elements, "
     "expected 3 (one per key)"},
    {"cubic_count.gltf", "cubic_count.gltf: animations[0].samplers[0].output: accessor 1 has 3 "
                         "elements, expected 9 (three per key: in-tangent, value, out-tangent)"},
    {"accessor_past_buffer_view.gltf",
     "accessor_past_buffer_view.gltf: accessors[1]: 3 elements of 12 bytes (stride 12) from "
     "byteOffset 16 read past the end of buffer view 1 (36 bytes)"},
    {"buffer_view_past_buffer.gltf", "buffer_view_past_buffer.gltf: bufferViews[1]: bytes 12 + "
                                     "400 lie past the end of buffer 0 (48 bytes)"},
    {"huge_count_without_view.gltf",
     "huge_count_without_view.gltf: accessors[1].count: 1000000000 elements of 12 bytes are more "
     "than all buffers hold (48 bytes)"},
    {"channel_target_out_of_range.gltf",
     "channel_target_out_of_range.gltf: animations[0].channels[0].target.node: node 9 does not "
     "exist (the file has 2)"},
    {"child_out_of_range.gltf",
     "child_out_of_range.gltf: nodes[0].children[1]: node 4 does not exist (the file has 2)"},
    {"node_cycle.gltf", "node_cycle.gltf: nodes[0].children: node 0 is its own ancestor (the node "
                        "hierarchy has a cycle)"},
    {"two_parents.gltf", "two_parents.gltf: nodes[2].children[0]: node 1 already has parent node "
                         "0; a node has at most one parent"},
    {"bad_interpolation.gltf", "bad_interpolation.gltf: animations[0].samplers[0].interpolation: "
                               "'SMOOTH', expected LINEAR, STEP or CUBICSPLINE"},
    {"wrong_output_type.gltf", "wrong_output_type.gltf: animations[0].samplers[0].output: "
                               "accessor 1 is VEC4 FLOAT, expected VEC3 FLOAT for translation"},
    {"duplicate_target.gltf", "duplicate_target.gltf: animations[0].channels[1].target: node 1 "
                              "translation is already animated by channels[0]"},
    {"non_increasing_times.gltf",
     "non_increasing_times.gltf: animations[0].samplers[0].input: key 2 at 0.5 s is not after "
     "key 1 at 0.5 s; times must increase"},
    {"nan_value.gltf", "nan_value.gltf: animations[0].samplers[0].output: element 1 is not finite"},
    {"zero_quaternion.gltf", "zero_quaternion.gltf: animations[0].samplers[0].output: key 1 is a "
                             "zero quaternion, not a rotation"},
    {"sparse_index_past_count.gltf",
     "sparse_index_past_count.gltf: animations[0].samplers[0].output: sparse index 0 of accessor "
     "1 is 2, expected less than its count 2"},
    {"too_long.gltf", "too_long.gltf: animations[0]: 1e+07 s at 1 fps with 2 joints needs 2e+07 "
                      "joint-frames, more than the limit of 16777216"},
    {"image_view_past_buffer.gltf", "image_view_past_buffer.gltf: tinygltf: images[0]: buffer "
                                    "view 1 lies past the end of buffer 0"},
    {"uri_outside_folder.gltf", "uri_outside_folder.gltf: buffers[0].uri: '../outside.bin' "
                                "points outside the input's folder"},
    {"uri_outside_encoded.gltf", "uri_outside_encoded.gltf: buffers[0].uri: "
                                 "'sub/%2E%2E/%2E%2E/outside.bin' points outside the input's "
                                 "folder"},
    {"uri_absolute.gltf",
     "uri_absolute.gltf: buffers[0].uri: '/etc/hostname' points outside the input's folder"},
    {"number_overflow.gltf", "number_overflow.gltf: invalid JSON: number overflow parsing '1e500'"},
    {"scene_lists_child.gltf", "scene_lists_child.gltf: scenes[0].nodes[1]: node 1 is a child of "
                               "node 0; a scene lists root nodes"},
    {"json_named_glb.glb", "json_named_glb.glb: not a binary glTF file: expected 'glTF' in its "
                           "first 4 bytes"},
    {"truncated.glb", "truncated.glb: truncated: the header says 696 bytes, the file has 100"},
    {"invalid_json.gltf",
     "invalid_json.gltf: invalid JSON: parse error at line 10, column 1: syntax error while "
     "parsing value - unexpected end of input; expected '[', '{', or a literal"},
};

INSTANTIATE_TEST_SUITE_P(Corpus, GltfBroken, ::testing::ValuesIn(kBrokenFiles),
                         [](const ::testing::TestParamInfo<BrokenFile>& param) {
                           std::string name = param.param.name;
                           for (char& c : name) {
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           }
                           return name;
                         });

TEST(GltfBroken, OutsideFileExistsSoOnlyTheFenceRefusesIt) {
  // uri_outside_folder.gltf names a real, valid buffer: reading it would succeed without the
  // check.
  EXPECT_TRUE(std::filesystem::exists(test::testData("gltf/outside.bin")));
}

// A scratch folder `input/` with a copy of external.gltf whose buffer URI is `uri`, beside a
// folder `elsewhere/` that holds the buffer; removed at the end of the test.
class FencedUris : public ::testing::Test {
protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("emotionize-gltf-fence-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root_ / "input");
    std::filesystem::create_directories(root_ / "elsewhere");
    std::filesystem::copy_file(test::testData("gltf/good/external.bin"),
                               root_ / "elsewhere" / "external.bin");
  }
  void TearDown() override {
    std::filesystem::current_path(previous_);
    std::filesystem::remove_all(root_);
  }
  std::filesystem::path inputWithUri(const std::string& uri) {
    std::ifstream in(test::testData("gltf/good/external.gltf"));
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::string original = "\"uri\": \"external.bin\"";
    text.replace(text.find(original), original.size(), "\"uri\": \"" + uri + "\"");
    const std::filesystem::path path = root_ / "input" / "model.gltf";
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path root_;
  std::filesystem::path previous_ = std::filesystem::current_path();
};

TEST_F(FencedUris, BufferInTheWorkingDirectoryIsNotRead) {
  // tinygltf looks in the working directory when the input's folder lacks the file.
  const std::filesystem::path input = inputWithUri("external.bin");
  std::filesystem::current_path(root_ / "elsewhere");
  const Result<MotionFile> file = readGltf(input);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), "model.gltf: tinygltf: File read error : ./external.bin : "
                                    "outside the input's folder");
}

TEST_F(FencedUris, SymlinkOutOfTheFolderIsNotFollowed) {
  std::filesystem::create_symlink(root_ / "elsewhere" / "external.bin",
                                  root_ / "input" / "link.bin");
  const Result<MotionFile> file = readGltf(inputWithUri("link.bin"));
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(),
            "model.gltf: tinygltf: File read error : " + (root_ / "input" / "link.bin").string() +
                " : outside the input's folder");
}

TEST_F(FencedUris, BufferInsideTheFolderIsRead) {
  std::filesystem::copy_file(root_ / "elsewhere" / "external.bin",
                             root_ / "input" / "external.bin");
  const Result<MotionFile> file = readGltf(inputWithUri("external.bin"));
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->clips.size(), 1U);
}

TEST(GltfBroken, DirectoryIsNotReadAsAFile) {
  const std::filesystem::path path = test::testData("gltf/good");
  const Result<MotionFile> file = readGltf(path);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), path.string() + ": expected a regular file, found a folder");
}

TEST(GltfBroken, MissingFileNamesItsPath) {
  const std::filesystem::path path = test::testData("gltf/broken/no_such_file.gltf");
  const Result<MotionFile> file = readGltf(path);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(),
            path.string() + ": cannot open the file: No such file or directory");
}

} // namespace
} // namespace emotionize
