// The BVH writer: Euler angles in every channel order, the input's layout kept, and a round trip
// of every shared BVH file that gives back each channel value within 1e-4 of the file's units
// (rotations near gimbal lock within 1e-4 / cos(middle angle), see difference()).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "io/bvh_reader.hpp"
#include "io/bvh_writer.hpp"
#include "support/conversion.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

std::string text(const std::vector<unsigned char>& bytes) {
  return {bytes.begin(), bytes.end()};
}

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> tokens(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string t; in >> t;) {
    out.push_back(t);
  }
  return out;
}

bool asNumber(const std::string& token, double& value) {
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

// Both texts, token by token: words equal, numbers within `tolerance` (in the file's units or
// degrees). With the file's layout, rotation values are compared within tolerance / cos(b),
// b the joint's middle angle in that frame (Euler angles are that ill-conditioned near gimbal
// lock; float quaternions give ~1e-5 degrees), capped at 20x; where the file's own track jumps
// by more than 180 degrees from one frame to the next (it wrapped), the value may come back a
// whole turn apart, since a continuous track cannot know where the file wraps. Empty when they
// agree, else the first difference.
std::string difference(const std::string& a, const std::string& b, double tolerance,
                       const BvhLayout* layout = nullptr) {
  const std::vector<std::string> ta = tokens(a);
  const std::vector<std::string> tb = tokens(b);
  if (ta.size() != tb.size()) {
    return std::to_string(ta.size()) + " tokens against " + std::to_string(tb.size());
  }
  // Per value of a frame line: is it a rotation, and where is its joint's middle angle.
  std::vector<int> middle;
  if (layout != nullptr) {
    for (const std::vector<BvhChannel>& channels : layout->channels) {
      const size_t start = middle.size();
      std::vector<size_t> rotations;
      for (size_t c = 0; c < channels.size(); ++c) {
        if (channels[c] >= BvhChannel::xRotation) {
          rotations.push_back(start + c);
        }
      }
      for (const BvhChannel channel : channels) {
        middle.push_back(channel >= BvhChannel::xRotation && rotations.size() == 3
                             ? static_cast<int>(rotations[1])
                             : -1);
      }
    }
  }
  const auto framesStart =
      static_cast<size_t>(std::find(ta.begin(), ta.end(), "Time:") - ta.begin() + 2);
  for (size_t i = 0; i < ta.size(); ++i) {
    double x = 0.0;
    double y = 0.0;
    if (asNumber(ta[i], x) && asNumber(tb[i], y)) {
      double allowed = tolerance;
      double off = std::abs(x - y);
      if (!middle.empty() && i >= framesStart) {
        const size_t value = (i - framesStart) % middle.size();
        if (middle[value] >= 0) {
          double middleAngle = 0.0;
          asNumber(ta[i - value + static_cast<size_t>(middle[value])], middleAngle);
          allowed = tolerance /
                    std::max(std::abs(std::cos(middleAngle * std::numbers::pi / 180.0)), 0.05);
          double before = x;
          if (i >= framesStart + middle.size() && asNumber(ta[i - middle.size()], before) &&
              std::abs(x - before) > 180.0) {
            off = std::abs(std::remainder(x - y, 360.0)); // the file jumped a turn: no track does
          }
        }
      }
      if (off > allowed) {
        return "token " + std::to_string(i) + ": " + ta[i] + " against " + tb[i];
      }
    } else if (ta[i] != tb[i]) {
      return "token " + std::to_string(i) + ": '" + ta[i] + "' against '" + tb[i] + "'";
    }
  }
  return "";
}

std::string oneJointFile(const std::string& rotationChannels, const std::string& frames) {
  return "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 90 0\n\tCHANNELS 6 Xposition Yposition Zposition " +
         rotationChannels +
         "\n\tJOINT Spine\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 Zrotation Xrotation "
         "Yrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 20 0\n\t\t}\n\t}\n}\nMOTION\nFrames: 3\n"
         "Frame Time: 0.0333333\n" +
         frames;
}

TEST(BvhWriter, EveryRotationOrderGivesTheFileBack) {
  const std::string frames = "1 90 2 30 -40 170 5 6 7\n"
                             "1.5 91 2 -120 60 -175 -5 80 179\n"
                             "2 92 2 10 89 20 0 0 0\n";
  for (const char* order : {"Xrotation Yrotation Zrotation", "Xrotation Zrotation Yrotation",
                            "Yrotation Xrotation Zrotation", "Yrotation Zrotation Xrotation",
                            "Zrotation Xrotation Yrotation", "Zrotation Yrotation Xrotation"}) {
    const std::string input = oneJointFile(order, frames);
    const Result<MotionFile> read = parseBvh(input, "one.bvh", {});
    ASSERT_TRUE(read) << read.error().message();
    const Result<std::vector<unsigned char>> written =
        encodeBvh(read->clips.front(), read->bvh.get());
    ASSERT_TRUE(written) << written.error().message();
    EXPECT_EQ(difference(input, text(*written), 1e-4), "") << order << "\n" << text(*written);
  }
}

// Angles past 180 degrees and the twin spelling (middle angle past 90) are what the file used
// in its first frame; later frames follow continuously (a turn of 350, 370, 390 degrees).
TEST(BvhWriter, KeepsTheFilesSpellingOfAnglesAndFollowsTurns) {
  const std::string frames = "0 90 0 350 100 200 0 0 0\n"
                             "0 90 0 370 100 200 0 0 0\n"
                             "0 90 0 390 100 200 0 0 0\n";
  const std::string input = oneJointFile("Yrotation Xrotation Zrotation", frames);
  const Result<MotionFile> read = parseBvh(input, "turn.bvh", {});
  ASSERT_TRUE(read) << read.error().message();
  const Result<std::vector<unsigned char>> written =
      encodeBvh(read->clips.front(), read->bvh.get());
  ASSERT_TRUE(written) << written.error().message();
  EXPECT_EQ(difference(input, text(*written), 1e-4), "") << text(*written);
}

TEST(BvhWriter, RefusesRotationChannelsThatRepeatAnAxis) {
  const std::string input = "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Zrotation "
                            "Xrotation Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3\n";
  const Result<MotionFile> read = parseBvh(input, "zxz.bvh", {});
  ASSERT_TRUE(read) << read.error().message();
  const Result<std::vector<unsigned char>> written =
      encodeBvh(read->clips.front(), read->bvh.get());
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().what.find("repeat an axis"), std::string::npos) << written.error().what;
}

// Without a layout (glTF input): ZYX rotations, positions on roots and moving joints, metres,
// and the parents' scale baked into the offsets, so model-space positions are kept.
TEST(BvhWriter, WritesAGltfSkeletonWithTheSameModelSpacePose) {
  Clip clip;
  clip.name = "rig";
  clip.fps = 24.0;
  Transform root;
  root.scale = glm::vec3(0.5F);
  root.rotation = glm::angleAxis(0.3F, glm::vec3(0, 1, 0));
  clip.skeleton.add("Armature", -1, root);
  clip.skeleton.add("hips", 0, Transform{glm::vec3(0.0F, 2.0F, 0.0F)});
  clip.skeleton.add("head", 1, Transform{glm::vec3(0.0F, 1.0F, 0.0F)});
  clip.resizeFrames(2);
  clip.local(1, 1).translation.x = 0.4F;
  clip.local(1, 2).rotation = glm::angleAxis(1.0F, glm::normalize(glm::vec3(1, 2, 3)));
  const Result<std::vector<unsigned char>> written = encodeBvh(clip, nullptr);
  ASSERT_TRUE(written) << written.error().message();
  const std::string bvh = text(*written);
  EXPECT_NE(bvh.find("ROOT Armature"), std::string::npos) << bvh;
  EXPECT_NE(bvh.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"),
            std::string::npos)
      << bvh;
  EXPECT_NE(bvh.find("JOINT head\n\t\t{\n\t\t\tOFFSET 0 0.5 0\n\t\t\tCHANNELS 3 Zrotation "
                     "Yrotation Xrotation"),
            std::string::npos)
      << bvh;
  BvhReadOptions metres;
  metres.scale_to_metres = 1.0;
  const Result<MotionFile> back = parseBvh(bvh, "rig.bvh", metres);
  ASSERT_TRUE(back) << back.error().message();
  const Clip& read = back->clips.front();
  ASSERT_EQ(read.frameCount(), 2);
  EXPECT_NEAR(read.fps, 24.0, 1e-9);
  for (int k = 0; k < 2; ++k) {
    std::vector<Transform> expected;
    std::vector<Transform> actual;
    localToModel(clip.skeleton, std::span(&clip.local(k, 0), 3), expected);
    localToModel(read.skeleton, std::span(&read.local(k, 0), 3), actual);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LT(glm::distance(expected[j].translation, actual[j].translation), 1e-5F)
          << clip.skeleton.names[j] << " frame " << k;
      EXPECT_LT(angleBetween(expected[j].rotation, actual[j].rotation), 1e-5F)
          << clip.skeleton.names[j] << " frame " << k;
    }
  }
}

TEST(BvhWriter, EverySharedBvhComesBackValueForValue) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  std::vector<std::filesystem::path> files = test::filesUnder(test::sharedData("bvh"), {".bvh"});
  for (const auto& file : test::filesUnder(test::sharedData("bandai-namco"), {".bvh"})) {
    files.push_back(file);
  }
  ASSERT_GT(files.size(), 100U);
  for (const std::filesystem::path& file : files) {
    const Result<MotionFile> read = readBvh(file, {});
    ASSERT_TRUE(read) << read.error().message();
    const Result<std::vector<unsigned char>> written =
        encodeBvh(read->clips.front(), read->bvh.get());
    ASSERT_TRUE(written) << file << ": " << written.error().message();
    EXPECT_EQ(difference(fileText(file), text(*written), 1e-4, read->bvh.get()), "") << file;
  }
}

} // namespace
} // namespace emotionize
