#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "io/bvh_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

using test::sharedData;
using test::testData;

MotionFile readOk(const std::filesystem::path& path, const BvhReadOptions& options = {}) {
  Result<MotionFile> file = readBvh(path, options);
  if (!file) {
    ADD_FAILURE() << file.error().message();
    return {};
  }
  return std::move(file).value();
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5F) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(BvhReader, RotationChannelsApplyInListedOrderIntrinsically) {
  const MotionFile file = readOk(testData("bvh/rotation_order.bvh"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  ASSERT_EQ(clip.skeleton.names, (std::vector<std::string>{"Base", "Arm", "Arm_end"}));
  ASSERT_EQ(clip.frameCount(), 2);
  // Frame 0: root "Yrotation 90 Xrotation 90" is R = Ry(90) * Rx(90). The arm at (0, 1, 0)
  // goes to Rx: (0, 0, 1), then Ry: (1, 0, 0); the wrong order would give (0, 0, 1).
  const std::vector<Transform> frame0 = modelPose(clip, 0);
  expectNear(frame0[1].translation, {1.0F, 0.0F, 0.0F});
  // The end site (0, 0, 1) from the arm: Rx: (0, -1, 0), Ry keeps it.
  expectNear(frame0[2].translation, {1.0F, -1.0F, 0.0F});
  // Frame 1: root moved by (10, 20, 30) cm; the arm's "Zrotation 90 Yrotation 90" turns the
  // end site's (0, 0, 1) by Ry: (1, 0, 0), then Rz: (0, 1, 0); the root's rotation takes that
  // to (1, 0, 0). The wrong order (Ry * Rz) would end at (1, 0, -1) from the arm.
  const std::vector<Transform> frame1 = modelPose(clip, 1);
  const glm::vec3 moved(0.1F, 0.2F, 0.3F);
  expectNear(frame1[1].translation, moved + glm::vec3(1.0F, 0.0F, 0.0F));
  expectNear(frame1[2].translation, moved + glm::vec3(2.0F, 0.0F, 0.0F));
  EXPECT_FALSE(clip.validate().has_value()) << *clip.validate();
}

TEST(BvhReader, ReadsCrlfTabsShortFrameTimeAndPositionChannels) {
  const MotionFile file = readOk(testData("bvh/crlf_tabs.bvh"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_EQ(clip.name, "crlf_tabs");
  // "Head_end" is a real joint, so Head's End Site gets a number.
  EXPECT_EQ(clip.skeleton.names, (std::vector<std::string>{"Hips", "Spine", "Head", "Head_end2",
                                                           "Head_end", "Head_end_end"}));
  EXPECT_EQ(clip.skeleton.parents, (std::vector<int>{-1, 0, 1, 2, 0, 4}));
  EXPECT_EQ(clip.frameCount(), 3);
  EXPECT_DOUBLE_EQ(clip.fps, 1.0 / 0.0333); // 30.03 is not within 1e-3 of 30: kept exact
  // Rest: OFFSET in metres with identity rotation (the file's height is 180 cm).
  expectNear(clip.skeleton.rest[1].translation, {0.0F, 0.1F, -1.2e-7F}, 1e-8F);
  EXPECT_EQ(clip.skeleton.rest[1].rotation, glm::quat(1.0F, 0.0F, 0.0F, 0.0F));
  // Position channels replace the OFFSET, on the root and on Spine.
  expectNear(clip.local(0, 0).translation, {0.015F, 0.9F, -0.02F});
  expectNear(clip.local(0, 1).translation, {0.0F, 0.12F, 0.0F});
  expectNear(clip.local(2, 1).translation, {0.005F, 0.12F, -1.2e-7F});
  // Joints without position channels keep their OFFSET.
  expectNear(clip.local(1, 2).translation, {0.0F, 0.6F, 0.0F});
  // Zrotation 180 then -179 is a 1 degree step: the quaternion track stays continuous.
  EXPECT_GT(glm::dot(clip.local(1, 0).rotation, clip.local(2, 0).rotation), 0.99F);
  EXPECT_FALSE(clip.validate().has_value()) << *clip.validate();
  ASSERT_EQ(file.notes.size(), 1U);
  EXPECT_EQ(file.notes[0], "centimetres detected (skeleton height 180 units); scaling by 0.01");
}

TEST(BvhReader, ParsesJointNamesWithSpacesAndSnapsFps) {
  const std::string text = "HIERARCHY\nROOT Bip01 Pelvis\n{\n OFFSET 0 0 0\n CHANNELS 3 "
                           "Xrotation Yrotation Zrotation\n JOINT Bip01 L Thigh\n {\n  OFFSET 0 "
                           "-1 0\n  CHANNELS 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.00833333\n"
                           "0 0 0\n";
  const Result<MotionFile> file = parseBvh(text, "dir/biped.bvh", {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Clip& clip = file->clips[0];
  EXPECT_EQ(clip.name, "biped");
  EXPECT_EQ(clip.skeleton.names, (std::vector<std::string>{"Bip01 Pelvis", "Bip01 L Thigh"}));
  EXPECT_DOUBLE_EQ(clip.fps, 120.0);
  EXPECT_EQ(file->notes[0], "metres detected (skeleton height 1 units); no scaling");
}

// `text` (a BVH) cut down to its frame line `frame`, "Frames: 1".
std::string withOnlyFrame(const std::string& text, int frame) {
  const size_t frames = text.find("Frames:");
  const size_t time = text.find("Frame Time:");
  const size_t firstLine = text.find('\n', time) + 1;
  size_t start = firstLine;
  for (int k = 0; k < frame; ++k) {
    start = text.find('\n', start) + 1;
  }
  return text.substr(0, frames) + "Frames: 1\n" + text.substr(time, firstLine - time) +
         text.substr(start, text.find('\n', start) + 1 - start);
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(const glm::quat& a, const glm::quat& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every frame of a clip is its line read alone (the reader's shortcuts for repeated values and
// its in-place hemisphere alignment change nothing but the sign of a rotation), and consecutive
// rotations lie in the same hemisphere.
void expectFramesAsReadAlone(const std::string& text, int frames) {
  const Result<MotionFile> file = parseBvh(text, "clip.bvh", {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Clip& clip = file->clips[0];
  ASSERT_EQ(clip.frameCount(), frames);
  for (int k = 0; k < frames; ++k) {
    const Result<MotionFile> alone = parseBvh(withOnlyFrame(text, k), "clip.bvh", {});
    ASSERT_TRUE(alone.ok()) << alone.error().message();
    for (int j = 0; j < clip.jointCount(); ++j) {
      const Transform& got = clip.local(k, j);
      const Transform& want = alone->clips[0].local(0, j);
      EXPECT_TRUE(sameBits(got.translation, want.translation)) << "frame " << k << " joint " << j;
      EXPECT_TRUE(sameBits(got.rotation, want.rotation) || sameBits(got.rotation, -want.rotation))
          << "frame " << k << " joint " << j;
      if (k > 0) {
        EXPECT_GE(glm::dot(got.rotation, clip.local(k - 1, j).rotation), 0.0F);
      }
    }
  }
}

TEST(BvhReader, RepeatedValuesAndHemisphereFlipsGiveEachLinesTransform) {
  // Joint B repeats its values while A turns past 180 degrees (its quaternion changes sign);
  // -0 and 0 give different translations (sign of zero), and repeats follow both.
  const std::string text = "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition "
                           "Yposition Zposition Zrotation Xrotation Yrotation\n JOINT B\n {\n  "
                           "OFFSET 0 1 0\n  CHANNELS 3 Yrotation Xrotation Zrotation\n  End "
                           "Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: 12\n"
                           "Frame Time: 0.04\n"
                           "0 0 0 170 10 0 5 -20 30\n"
                           "-0 0 0 179 10 0 5 -20 30\n"
                           "-0 0 0 -179 10 0 5 -20 30\n"
                           "0 0 0 -170 10 0 5 -20 30\n"
                           "0 0 0 -170 10 0 5 -20 31\n"
                           "0 0 0 -170 10 0 -0 -20 31\n"
                           "0 0 0 -170 10 0 0 -20 31\n"
                           "0 0 0 -170 10 0 0 -20 31\n"
                           // Tokens that extend the previous one, or differ past byte 8 or 16.
                           "0 0 0 -170 10 0 0 -20 311\n"
                           "0 0 0 -170.000000001 10 0 0 -20 31.0000000000000001\n"
                           "0 0 0 -170.000000002 10 0 0 -20 31.0000000000000002\n"
                           "0 0 0 -170.000000002 10 0 0 -20 31.0000000000000002\n";
  expectFramesAsReadAlone(text, 12);
}

TEST(BvhReaderShared, RokokoDanceFramesAsReadAlone) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/rokoko_jesse_dance.bvh");
  std::ifstream in(sharedData("bvh/animated-drawings/rokoko_jesse_dance.bvh"), std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The first 60 frames (fingers hold still while the body moves).
  const size_t time = text.find("Frame Time:");
  size_t end = text.find('\n', time) + 1;
  for (int k = 0; k < 60; ++k) {
    end = text.find('\n', end) + 1;
  }
  text.resize(end);
  const size_t frames = text.find("Frames:");
  text.replace(frames, text.find('\n', frames) - frames, "Frames: 60");
  expectFramesAsReadAlone(text, 60);
}

TEST(BvhReader, RefusesAClipBeyondTheTransformLimit) {
  // 300 End Sites under a one-channel root and 60000 one-value frame lines: the text is small
  // but the clip would hold 18 million transforms.
  std::string text = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 0; i < 300; ++i) {
    text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  }
  text += "}\nMOTION\nFrames: 60000\nFrame Time: 0.01\n";
  for (int i = 0; i < 60000; ++i) {
    text += "0\n";
  }
  const Result<MotionFile> file = parseBvh(text, "wide.bvh", {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), "wide.bvh:1208:9: expected at most 16777216 joint transforms "
                                    "in the clip, found 60000 frames of 301 joints");
}

TEST(BvhReader, RefusesAFileTooLargeToHold) {
  // A sparse file: 1 GiB + 1 byte long without taking disk space; it is refused unread.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "emotionize_bvh_reader_huge.bvh";
  std::filesystem::remove(path);
  std::ofstream(path).put('H');
  std::filesystem::resize_file(path, (std::uintmax_t{1} << 30) + 1);
  const Result<MotionFile> file = readBvh(path, {});
  std::filesystem::remove(path);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(),
            path.string() + ": expected a BVH file of at most 1073741824 bytes, found 1073741825");
}

TEST(BvhReader, ScaleOptionOverridesDetection) {
  BvhReadOptions options;
  options.scale_to_metres = 0.02;
  const MotionFile file = readOk(testData("bvh/crlf_tabs.bvh"), options);
  ASSERT_EQ(file.clips.size(), 1U);
  expectNear(file.clips[0].skeleton.rest[0].translation, {0.0F, 1.8F, 0.0F});
  EXPECT_EQ(file.notes[0], "scale 0.02 given by --bvh-scale (skeleton height 180 units, 3.6 m)");
}

TEST(BvhReader, RejectsNonPositiveScaleOption) {
  BvhReadOptions options;
  options.scale_to_metres = -1.0;
  const Result<MotionFile> file = readBvh(testData("bvh/crlf_tabs.bvh"), options);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), "--bvh-scale: expected a positive finite scale, found -1");
}

TEST(BvhReader, MissingFileAndFolderAreErrors) {
  const std::filesystem::path path = testData("bvh/does_not_exist.bvh");
  const Result<MotionFile> file = readBvh(path, {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(),
            path.string() + ": cannot open the file: No such file or directory");
  const Result<MotionFile> folder = readBvh(testData("bvh"), {});
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().message(),
            testData("bvh").string() + ": expected a regular file, found a folder");
}

struct BrokenFile {
  std::string name;
  std::string message; // after "path:"
};

class BvhBrokenFile : public testing::TestWithParam<BrokenFile> {};

TEST_P(BvhBrokenFile, ReportsLocationAndExpectation) {
  const std::filesystem::path path = testData("bvh/" + GetParam().name);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const Result<MotionFile> file = readBvh(path, {});
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), path.string() + ":" + GetParam().message);
}

const char* const kChannelNames =
    "a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)";

INSTANTIATE_TEST_SUITE_P(
    OneDefectEach, BvhBrokenFile,
    testing::Values(
        BrokenFile{"missing_hierarchy.bvh", "1:1: expected HIERARCHY, found 'ROOT'"},
        BrokenFile{"missing_channel_count.bvh",
                   "9:12: expected a channel count, found 'Zrotation'"},
        BrokenFile{"channel_count_too_large.bvh",
                   "9:12: expected a channel count from 0 to 6, found 9"},
        BrokenFile{"unknown_channel.bvh",
                   std::string("9:34: expected ") + kChannelNames + ", found 'Wrotation'"},
        BrokenFile{"missing_offset.bvh", "8:3: expected OFFSET, found 'CHANNELS'"},
        BrokenFile{"infinite_offset.bvh", "8:12: expected a finite number, found 'inf'"},
        BrokenFile{"duplicate_joint.bvh",
                   "6:8: duplicate joint name 'Hips' (first used on line 2)"},
        BrokenFile{"missing_brace.bvh", "15:1: expected JOINT, End Site or '}', found 'MOTION'"},
        BrokenFile{"truncated.bvh", "12:15: expected a number, found end of file"},
        BrokenFile{"zero_frame_time.bvh",
                   "18:13: expected a positive frame time in seconds, found 0"},
        BrokenFile{"huge_frame_count.bvh",
                   "17:9: expected a frame count the file can hold: 1000000000 frames of 9 "
                   "values do not fit in the 65 bytes that follow"},
        BrokenFile{"missing_value.bvh",
                   "20:20: expected 9 values (one per channel) in frame 1, found 8"},
        BrokenFile{"extra_value.bvh",
                   "20:24: expected 9 values (one per channel) in frame 1, found 11"},
        BrokenFile{"non_numeric_value.bvh", "20:11: expected a number, found '2O'"},
        BrokenFile{"nan_value.bvh", "20:8: expected a finite number, found 'nan'"},
        BrokenFile{"frames_more_than_lines.bvh",
                   "21:1: expected 3 frames (the Frames: count on line 17), found 2"},
        BrokenFile{"frames_fewer_than_lines.bvh",
                   "20:1: expected 1 frames (the Frames: count on line 17), found more frame "
                   "lines"}),
    [](const testing::TestParamInfo<BrokenFile>& param) {
      return param.param.name.substr(0, param.param.name.find('.'));
    });

// Every BVH of the shared corpus: parses, validates, and comes out a plausible human.
std::vector<std::filesystem::path> sharedBvhFiles() {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"bvh", "bandai-namco"}) {
    const std::filesystem::path root = sharedData(folder);
    if (!std::filesystem::exists(root)) {
      continue;
    }
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() == ".bvh") {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(BvhReaderShared, EveryFileParsesValidatesAndHasAHumanHeight) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco");
  const std::vector<std::filesystem::path> files = sharedBvhFiles();
  EXPECT_GE(files.size(), 65U);
  for (const std::filesystem::path& path : files) {
    SCOPED_TRACE(path.string());
    const MotionFile file = readOk(path);
    ASSERT_EQ(file.clips.size(), 1U);
    const Clip& clip = file.clips[0];
    const std::optional<std::string> problem = clip.validate();
    EXPECT_FALSE(problem.has_value()) << *problem;
    const float height = restPoseExtent(clip.skeleton);
    EXPECT_GT(height, 1.2F) << file.notes[0];
    EXPECT_LT(height, 2.2F) << file.notes[0];
  }
}

TEST(BvhReaderShared, RokokoDanceKnownValues) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/rokoko_jesse_dance.bvh");
  const MotionFile file = readOk(sharedData("bvh/animated-drawings/rokoko_jesse_dance.bvh"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_EQ(clip.frameCount(), 1007);
  EXPECT_DOUBLE_EQ(clip.fps, 100.0);
  EXPECT_EQ(clip.jointCount(), 73);
  EXPECT_EQ(clip.name, "rokoko_jesse_dance");
  // "OFFSET 0.0000 94.0000 0.0000" on the root, in centimetres.
  expectNear(clip.skeleton.rest[0].translation, {0.0F, 0.94F, 0.0F});
  // Frame 0 begins "-6.2023 87.7332 -161.6986".
  expectNear(clip.local(0, 0).translation, {-0.062023F, 0.877332F, -1.616986F});
  const int leftArm = clip.skeleton.find("LeftArm");
  ASSERT_GE(leftArm, 0);
  expectNear(clip.skeleton.rest[leftArm].translation, {0.134599F, 0.0F, 0.0F});
}

TEST(BvhReaderShared, BandaiWalkKnownValues) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  const MotionFile file =
      readOk(sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_EQ(clip.frameCount(), 195);
  EXPECT_DOUBLE_EQ(clip.fps, 30.0); // Frame Time: 0.0333333
  const int spine = clip.skeleton.find("Spine");
  ASSERT_GE(spine, 0);
  expectNear(clip.skeleton.rest[spine].translation, {0.157357F, 0.0F, 0.0F});
  // Hips has position channels: frame 0 gives "-1.71443 90.2704 -407.123".
  const int hips = clip.skeleton.find("Hips");
  ASSERT_GE(hips, 0);
  expectNear(clip.local(0, hips).translation, {-0.0171443F, 0.902704F, -4.07123F});
  EXPECT_EQ(file.notes[0], "centimetres detected (skeleton height 183.7 units); scaling by 0.01");
  ASSERT_EQ(file.notes.size(), 2U);
  EXPECT_EQ(file.notes[1], "frame time 0.0333333 s is 30.00003 fps; using 30 fps");
}

TEST(BvhReaderShared, CmuAndFairUnitsAreScaledToANominalHeight) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/cmu1_jumping_jacks.bvh");
  const MotionFile cmu = readOk(sharedData("bvh/animated-drawings/cmu1_jumping_jacks.bvh"));
  ASSERT_EQ(cmu.clips.size(), 1U);
  EXPECT_EQ(cmu.clips[0].frameCount(), 125);
  EXPECT_NEAR(restPoseExtent(cmu.clips[0].skeleton), 1.7F, 1e-4F);
  EXPECT_NE(cmu.notes[0].find("units not recognised"), std::string::npos) << cmu.notes[0];
  const MotionFile fair = readOk(sharedData("bvh/animated-drawings/fair1_wave_hello.bvh"));
  ASSERT_EQ(fair.clips.size(), 1U);
  EXPECT_EQ(fair.clips[0].frameCount(), 839);
  EXPECT_NEAR(fair.clips[0].fps, 1.0 / 0.008342, 1e-9);
  EXPECT_NEAR(restPoseExtent(fair.clips[0].skeleton), 1.7F, 1e-4F);
}

} // namespace
} // namespace emotionize
