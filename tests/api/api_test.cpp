// The public API (include/emotionize/), through its headers only, as a program linking
// libemotionize sees it: in-memory and file loading give the same variant, errors are values
// naming the source, intensity 0 is the identity, a clip built in memory converts, reports
// and outputs are what the command line writes, and distinct clips convert in parallel.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <emotionize/emotionize.hpp>

#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<unsigned char> bytesOf(const std::string& text) {
  return {text.begin(), text.end()};
}

template <class T> const T& ok(const Result<T>& result) {
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message());
  return result.value();
}

api::Profile profile(const std::string& name) {
  return ok(api::shippedProfile(name));
}

std::vector<unsigned char> convert(const api::Motion& motion, const std::string& emotion,
                                   const api::ApplyOptions& options = {}) {
  const api::PreparedMotion prepared = ok(api::prepare(motion));
  const api::Variant variant = ok(api::applyEmotion(prepared, profile(emotion), options));
  return ok(api::encode(variant));
}

const fs::path kWalk = fs::path(EMOTIONIZE_SOURCE_DIR) / "samples/walk.bvh";
const fs::path kWave = fs::path(EMOTIONIZE_SOURCE_DIR) / "samples/wave.gltf";

TEST(Api, BvhTextInMemoryGivesTheFilesVariant) {
  const api::Motion fromFile = ok(api::loadMotionFile(kWalk));
  const api::Motion fromText = ok(api::loadBvhText(readText(kWalk), kWalk.string()));
  EXPECT_EQ(fromText.format(), "bvh");
  EXPECT_EQ(fromText.animationName(0), "walk");
  EXPECT_EQ(convert(fromFile, "sad"), convert(fromText, "sad"));
}

TEST(Api, GltfBytesInMemoryGiveTheFilesVariant) {
  const api::Motion fromFile = ok(api::loadMotionFile(kWave));
  const std::vector<unsigned char> bytes = bytesOf(readText(kWave));
  const api::Motion fromBytes = ok(api::loadGltfBytes(bytes, "wave.gltf"));
  EXPECT_EQ(fromBytes.format(), "gltf");
  api::EncodeOptions glb;
  glb.format = api::OutputFormat::glb;
  const auto variantOf = [&](const api::Motion& motion) {
    const api::Variant variant = ok(api::applyEmotion(ok(api::prepare(motion)), profile("angry")));
    return ok(api::encode(variant, glb));
  };
  EXPECT_EQ(variantOf(fromFile), variantOf(fromBytes));
}

TEST(Api, GltfInMemoryMayNotNameFiles) {
  const std::string text = R"({"asset": {"version": "2.0"},
    "buffers": [{"uri": "data.bin", "byteLength": 4}]})";
  const Result<api::Motion> motion = api::loadGltfBytes(bytesOf(text), "rig.gltf");
  ASSERT_FALSE(motion.ok());
  EXPECT_NE(motion.error().message().find("rig.gltf"), std::string::npos)
      << motion.error().message();
  EXPECT_NE(motion.error().message().find("held in memory"), std::string::npos)
      << motion.error().message();
}

TEST(Api, BadInputIsAnErrorNamingTheLine) {
  const Result<api::Motion> motion =
      api::loadBvhText("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n", "broken.bvh");
  ASSERT_FALSE(motion.ok());
  EXPECT_EQ(motion.error().where.rfind("broken.bvh:", 0), 0U) << motion.error().message();
}

TEST(Api, ProfileErrorsNameTheKeyAndUnknownNamesSuggest) {
  const Result<api::Profile> bad =
      api::parseProfile(R"({"name": "x", "speed": {"tempo": 1.2}})", "x.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("x.json: /speed/tempo"), std::string::npos)
      << bad.error().message();
  const Result<api::Profile> unknown = api::shippedProfile("sadd");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message().find("did you mean 'sad'"), std::string::npos)
      << unknown.error().message();
  const Result<api::Profile> fromFolder = api::shippedProfile("sad", api::shippedProfilesFolder());
  ASSERT_TRUE(fromFolder.ok());
  EXPECT_EQ(fromFolder->name(), "sad");
  const std::vector<api::ShippedProfile> shipped = api::listShippedProfiles();
  EXPECT_TRUE(std::any_of(shipped.begin(), shipped.end(),
                          [](const api::ShippedProfile& p) { return p.name == "neutral"; }));
}

TEST(Api, IntensityZeroGivesTheInputsMotion) {
  const api::Motion motion = ok(api::loadMotionFile(kWalk));
  api::ApplyOptions none;
  none.intensity = 0.0;
  none.constraints = false;
  const api::Variant variant =
      ok(api::applyEmotion(ok(api::prepare(motion)), profile("angry"), none));
  const api::ClipData in = motion.clip(0);
  const api::ClipData out = variant.clip(0);
  ASSERT_EQ(in.frames.size(), out.frames.size());
  float largest = 0.0F;
  for (std::size_t i = 0; i < in.frames.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      largest = std::max(largest, std::abs(in.frames[i].rotation[c] - out.frames[i].rotation[c]));
    }
  }
  EXPECT_LT(largest, 1e-5F);
  api::ApplyOptions tooMuch;
  tooMuch.intensity = 3.0;
  EXPECT_FALSE(api::applyEmotion(ok(api::prepare(motion)), profile("sad"), tooMuch).ok());
}

TEST(Api, AVariantIsSlowerOrFasterAsItsProfileSays) {
  const api::PreparedMotion prepared = ok(api::prepare(ok(api::loadMotionFile(kWalk))));
  EXPECT_GT(prepared.periodCount(0), 1U);
  const api::Variant sad = ok(api::applyEmotion(prepared, profile("sad")));
  const api::Variant angry = ok(api::applyEmotion(prepared, profile("angry")));
  EXPECT_EQ(sad.animationName(0), "walk_sad");
  EXPECT_GT(sad.durationRatio(0), 1.1);
  EXPECT_LT(angry.durationRatio(0), 0.95);
}

TEST(Api, AClipBuiltInMemoryConvertsAndIsChecked) {
  api::ClipData clip = ok(api::loadMotionFile(kWalk)).clip(0);
  clip.name = "";
  const api::Motion motion = ok(api::Motion::fromClips({clip}, "hero.glb"));
  EXPECT_EQ(motion.format(), "clips");
  const api::Variant variant = ok(api::applyEmotion(ok(api::prepare(motion)), profile("happy")));
  EXPECT_EQ(variant.animationName(0), "hero_happy");
  const std::vector<unsigned char> glb = ok(api::encode(variant));
  const fs::path out = fs::temp_directory_path() / ("api_test_" + std::to_string(::getpid()));
  fs::create_directories(out);
  ASSERT_TRUE(api::writeFileAtomically(out / "hero.happy.glb", glb).ok());
  const test::ValidatorReport report = test::validateGltfFile(out / "hero.happy.glb");
  EXPECT_EQ(report.failure, "");
  EXPECT_EQ(report.errors, 0);
  EXPECT_EQ(report.warnings, 0);
  fs::remove_all(out);

  api::ClipData broken = clip;
  broken.joints[1].parent = 5; // after itself
  const Result<api::Motion> refused = api::Motion::fromClips({broken}, "hero.glb");
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("hero.glb: clips[0]: joint 1"), std::string::npos)
      << refused.error().message();
  api::ClipData ragged = clip;
  ragged.frames.pop_back();
  EXPECT_FALSE(api::Motion::fromClips({ragged}, "hero.glb").ok());
}

TEST(Api, ReportAndBvhOutput) {
  const api::PreparedMotion prepared = ok(api::prepare(ok(api::loadMotionFile(kWalk))));
  const api::Variant sad = ok(api::applyEmotion(prepared, profile("sad")));
  const api::ReportedVariant reported[] = {{&sad, "out/walk.sad.glb"}};
  const std::string report = api::reportJson(prepared, reported);
  EXPECT_NE(report.find("\"schema\": \"emotionize-report/1\""), std::string::npos);
  EXPECT_NE(report.find("\"output\": \"walk.sad.glb\""), std::string::npos);
  EXPECT_NE(report.find("\"orientation\""), std::string::npos);
  EXPECT_EQ(api::reportJson(prepared).find("walk.sad.glb"), std::string::npos);
  api::EncodeOptions bvh;
  bvh.format = api::OutputFormat::bvh;
  const std::vector<unsigned char> text = ok(api::encode(sad, bvh));
  EXPECT_EQ(std::string(text.begin(), text.begin() + 9), "HIERARCHY");
}

TEST(Api, DistinctClipsConvertInParallelAsTheyDoAlone) {
  const api::Motion walk = ok(api::loadMotionFile(kWalk));
  const api::Motion wave = ok(api::loadMotionFile(kWave));
  const std::vector<unsigned char> walkAlone = convert(walk, "sad");
  const std::vector<unsigned char> waveAlone = convert(wave, "angry");
  std::vector<unsigned char> walkThreaded;
  std::vector<unsigned char> waveThreaded;
  std::thread first([&] { walkThreaded = convert(walk, "sad"); });
  std::thread second([&] { waveThreaded = convert(wave, "angry"); });
  first.join();
  second.join();
  EXPECT_EQ(walkThreaded, walkAlone);
  EXPECT_EQ(waveThreaded, waveAlone);
}

TEST(Api, VersionOfHeadersAndLibraryAgree) {
  EXPECT_STREQ(api::libraryVersion(), api::kVersion);
  EXPECT_EQ(std::string(api::kVersion), std::to_string(api::kVersionMajor) + "." +
                                            std::to_string(api::kVersionMinor) + "." +
                                            std::to_string(api::kVersionPatch));
}

} // namespace
} // namespace emotionize
