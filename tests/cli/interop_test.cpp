// Outputs as engines and DCC tools import them: BVH input turned to +Y up, animation names
// that say which variant they are (and do not collide in one three.js scene), --combine's one
// file with every variant, and --format bvh.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "core/pose.hpp"
#include "io/bvh_reader.hpp"
#include "io/gltf_reader.hpp"
#include "io/gltf_writer.hpp"
#include "io/motion_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "pipeline/upright.hpp"
#include "support/conversion.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::quoted;

MotionFile readOrFail(const fs::path& path, const ReadOptions& options = {}) {
  Result<MotionFile> file = readMotionFile(path, options);
  EXPECT_TRUE(file) << file.error().message();
  return file ? std::move(file.value()) : MotionFile{};
}

std::vector<std::string> clipNames(const MotionFile& file) {
  std::vector<std::string> names;
  for (const Clip& clip : file.clips) {
    names.push_back(clip.name);
  }
  return names;
}

// Every joint of `a` against the joint of the same name in `b`, in model space, every frame.
void expectSamePose(const Clip& a, const Clip& b, float tolerance, const std::string& what) {
  ASSERT_EQ(a.frameCount(), b.frameCount()) << what;
  int compared = 0;
  for (int k = 0; k < a.frameCount(); ++k) {
    const std::vector<Transform> ma = modelPose(a, k);
    const std::vector<Transform> mb = modelPose(b, k);
    for (int j = 0; j < a.jointCount(); ++j) {
      const int jb = b.skeleton.find(a.skeleton.names[j]);
      ASSERT_GE(jb, 0) << what << ": " << a.skeleton.names[j];
      ASSERT_LT(glm::distance(ma[j].translation, mb[jb].translation), tolerance)
          << what << ": " << a.skeleton.names[j] << " frame " << k;
      ASSERT_LT(angleBetween(ma[j].rotation, mb[jb].rotation), tolerance)
          << what << ": " << a.skeleton.names[j] << " frame " << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0) << what;
}

// Local transforms, joint by joint (same skeleton), within `tolerance`.
void expectSameLocals(const Clip& a, const Clip& b, float tolerance, const std::string& what) {
  ASSERT_EQ(a.skeleton.names, b.skeleton.names) << what;
  ASSERT_EQ(a.frames.size(), b.frames.size()) << what;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    ASSERT_LT(glm::distance(a.frames[i].translation, b.frames[i].translation), tolerance)
        << what << " transform " << i;
    ASSERT_LT(angleBetween(a.frames[i].rotation, b.frames[i].rotation), tolerance)
        << what << " transform " << i;
  }
}

nlohmann::json readJson(const fs::path& path) {
  return nlohmann::json::parse(test::readText(path));
}

class InteropTest : public test::ScratchTest {};

TEST_F(InteropTest, ZUpFairCaptureComesOutStandingAlongY) {
  EMOTIONIZE_REQUIRE_SHARED("bvh/animated-drawings/fair1_wave_hello.bvh");
  const fs::path input = test::sharedData("bvh/animated-drawings/fair1_wave_hello.bvh");
  const test::CliResult result =
      run(quoted(input) + " -e neutral,sad -o " + quoted(scratch_) + " -q");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json report = readJson(scratch_ / "fair1_wave_hello.report.json");
  EXPECT_EQ(report["input"]["orientation"]["up"], "+z");
  EXPECT_EQ(report["input"]["orientation"]["turned"], true);
  for (const char* output : {"fair1_wave_hello.neutral.glb", "fair1_wave_hello.sad.glb"}) {
    const MotionFile file = readOrFail(scratch_ / output);
    const Clip& clip = file.clips.front();
    const int head = clip.skeleton.find("Head");
    const int hips = clip.skeleton.find("Hips");
    ASSERT_GE(head, 0);
    ASSERT_GE(hips, 0);
    for (int k = 0; k < clip.frameCount(); ++k) {
      const std::vector<Transform> model = modelPose(clip, k);
      ASSERT_GT(model[head].translation.y - model[hips].translation.y, 0.3F)
          << output << " frame " << k;
    }
  }
}

TEST_F(InteropTest, YUpBvhKeepsItsAxes) {
  const fs::path input = test::sourceDir() / "samples/walk.bvh";
  ASSERT_EQ(run(quoted(input) + " -e neutral -o " + quoted(scratch_) + " -q").exit_code, 0);
  const nlohmann::json report = readJson(scratch_ / "walk.report.json");
  EXPECT_EQ(report["input"]["orientation"]["up"], "+y");
  EXPECT_EQ(report["input"]["orientation"]["turned"], false);
  expectSamePose(readOrFail(input).clips.front(),
                 readOrFail(scratch_ / "walk.neutral.glb").clips.front(), 1e-5F, "walk");
}

TEST_F(InteropTest, AnimationNamesFollowThePattern) {
  const fs::path input = test::sourceDir() / "samples/walk.bvh";
  ASSERT_EQ(
      run(quoted(input) + " -e sad,angry,neutral -o " + quoted(scratch_ / "a") + " -q").exit_code,
      0);
  EXPECT_EQ(clipNames(readOrFail(scratch_ / "a/walk.sad.glb")),
            std::vector<std::string>{"walk_sad"});
  EXPECT_EQ(clipNames(readOrFail(scratch_ / "a/walk.angry.glb")),
            std::vector<std::string>{"walk_angry"});
  EXPECT_EQ(clipNames(readOrFail(scratch_ / "a/walk.neutral.glb")),
            std::vector<std::string>{"walk"});
  const nlohmann::json report = readJson(scratch_ / "a/walk.report.json");
  EXPECT_EQ(report["animations"][0]["emotions"]["sad"]["animation"], "walk_sad");

  ASSERT_EQ(run(quoted(input) + " -e sad --clip-name '{emotion}-{name}-{index}' -o " +
                quoted(scratch_ / "b") + " -q")
                .exit_code,
            0);
  EXPECT_EQ(clipNames(readOrFail(scratch_ / "b/walk.sad.glb")),
            std::vector<std::string>{"sad-walk-0"});

  const test::CliResult bad = run(quoted(input) + " --clip-name '{stem}' -o " + quoted(scratch_));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--clip-name"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("expected {name}, {emotion} or {index}"), std::string::npos) << bad.err;
}

// Unnamed glTF animations are named after the file: {stem}, or {stem}_{index} for several.
TEST_F(InteropTest, UnnamedAnimationsAreNamedAfterTheFile) {
  const MotionFile wave = readOrFail(test::sourceDir() / "samples/wave.gltf");
  for (const int count : {1, 2}) {
    std::vector<Clip> clips(static_cast<size_t>(count), wave.clips.front());
    const fs::path unnamed = scratch_ / ("unnamed" + std::to_string(count) + ".gltf");
    GltfWriteOptions options;
    options.container = GltfContainer::gltf;
    options.animation_names.assign(clips.size(), "");
    ASSERT_TRUE(writeGltf(unnamed, clips, wave.gltf.get(), options));
    ASSERT_EQ(run(quoted(unnamed) + " -e sad -q").exit_code, 0);
    const std::string stem = unnamed.stem().string();
    const MotionFile sad = readOrFail(scratch_ / (stem + ".sad.gltf"));
    const std::vector<std::string> expected =
        count == 1 ? std::vector<std::string>{stem + "_sad"}
                   : std::vector<std::string>{stem + "_0_sad", stem + "_1_sad"};
    EXPECT_EQ(clipNames(sad), expected);
  }
}

// Imports both variants into one three.js scene (three's GLTFLoader, on node) and lists clips.
nlohmann::json importIntoThree(const std::vector<fs::path>& files) {
  std::string command = "node " + quoted(test::sourceDir() / "scripts/three-import.mjs");
  for (const fs::path& file : files) {
    command += " " + quoted(file);
  }
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  std::string output;
  char chunk[4096];
  for (size_t n = 0; pipe != nullptr && (n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0;) {
    output.append(chunk, n);
  }
  const int status = pipe == nullptr ? -1 : ::pclose(pipe);
  const nlohmann::json document = nlohmann::json::parse(output, nullptr, false);
  EXPECT_EQ(status, 0) << "three-import.mjs failed (run `npm ci`): " << output;
  return document;
}

TEST_F(InteropTest, TwoVariantsInOneThreeJsSceneDoNotCollide) {
  const fs::path input = test::sourceDir() / "samples/walk.bvh";
  ASSERT_EQ(run(quoted(input) + " -e sad,angry -o " + quoted(scratch_) + " -q").exit_code, 0);
  const nlohmann::json scene =
      importIntoThree({scratch_ / "walk.sad.glb", scratch_ / "walk.angry.glb"});
  ASSERT_TRUE(scene.contains("files")) << scene.dump();
  for (const nlohmann::json& file : scene["files"]) {
    ASSERT_FALSE(file.contains("error")) << file.dump();
    EXPECT_GE(file["skinned_meshes"].get<int>(), 1) << file.dump();
    EXPECT_GT(file["bones"].get<int>(), 10) << file.dump();
  }
  EXPECT_EQ(scene["files"][0]["clips"][0]["name"], "walk_sad");
  EXPECT_EQ(scene["files"][1]["clips"][0]["name"], "walk_angry");
  EXPECT_EQ(scene["scene_clip_names"], (nlohmann::json{"walk_sad", "walk_angry"}));
}

// --combine: one file per input with the originals and every variant, each animation equal to
// the one in the separate file.
void expectCombinedMatchesSeparate(const fs::path& combined, const fs::path& separateFolder,
                                   const std::string& stem, const std::string& extension,
                                   const std::vector<std::string>& emotions) {
  const MotionFile all = readOrFail(combined);
  const MotionFile neutral = readOrFail(separateFolder / (stem + ".neutral." + extension));
  const size_t count = neutral.clips.size();
  ASSERT_EQ(all.clips.size(), count * (1 + emotions.size())) << combined;
  for (size_t a = 0; a < count; ++a) {
    EXPECT_EQ(all.clips[a].name, neutral.clips[a].name);
    expectSameLocals(neutral.clips[a], all.clips[a], 1e-6F, combined.string() + " original");
  }
  for (size_t e = 0; e < emotions.size(); ++e) {
    const MotionFile variant =
        readOrFail(separateFolder / (stem + "." + emotions[e] + "." + extension));
    for (size_t a = 0; a < count; ++a) {
      const Clip& got = all.clips[count * (1 + e) + a];
      EXPECT_EQ(got.name, variant.clips[a].name);
      EXPECT_EQ(got.name, neutral.clips[a].name + "_" + emotions[e]);
      expectSameLocals(variant.clips[a], got, 1e-6F, combined.string() + " " + got.name);
    }
  }
}

TEST_F(InteropTest, CombineHoldsEveryVariantOfEverySharedInput) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  std::vector<fs::path> inputs = {
      test::sharedData("gltf/CesiumMan/CesiumMan.gltf"),
      test::sharedData("gltf/RiggedFigure/RiggedFigure.gltf"),
      test::sharedData("gltf/RobotExpressive/RobotExpressive.glb"),
      test::sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh"),
      test::sourceDir() / "samples/wave.gltf"};
  for (const fs::path& bvh : test::filesUnder(test::sharedData("bvh"), {".bvh"})) {
    inputs.push_back(bvh);
  }
  std::string list;
  for (const fs::path& input : inputs) {
    list += quoted(input) + " ";
  }
  const std::vector<std::string> emotions = {"angry", "sad", "happy"};
  ASSERT_EQ(
      run(list + "--combine -e angry,sad,happy -q -o " + quoted(scratch_ / "combined")).exit_code,
      0);
  ASSERT_EQ(
      run(list + "-e neutral,angry,sad,happy -q -o " + quoted(scratch_ / "separate")).exit_code, 0);
  std::vector<fs::path> combined;
  for (const fs::path& input : inputs) {
    const std::string extension = input.extension() == ".gltf" ? "gltf" : "glb";
    combined.push_back(scratch_ / "combined" / (input.stem().string() + ".emotions." + extension));
    expectCombinedMatchesSeparate(combined.back(), scratch_ / "separate", input.stem().string(),
                                  extension, emotions);
    const nlohmann::json report =
        readJson(scratch_ / "combined" / (input.stem().string() + ".report.json"));
    const nlohmann::json& first = report["animations"][0];
    EXPECT_EQ(first["original"]["output"], combined.back().filename().string());
    EXPECT_EQ(first["emotions"]["sad"]["output"], combined.back().filename().string());
    EXPECT_EQ(first["emotions"]["sad"]["animation"],
              first["original"]["animation"].get<std::string>() + "_sad");
  }
  for (const test::ValidatorReport& report : test::validateGltfFiles(combined)) {
    ASSERT_TRUE(report.failure.empty()) << report.failure;
    // The separate files add nothing to the input's own problems (tests/io/validator_test.cpp):
    // CesiumMan's weights are not normalized, the samples and BVH outputs are clean.
    const fs::path separate =
        scratch_ / "separate" /
        report.path.filename().string().replace(report.path.filename().string().find(".emotions."),
                                                10, ".neutral.");
    const std::vector<test::ValidatorReport> alone = test::validateGltfFiles({separate});
    EXPECT_EQ(report.problems(), alone.front().problems()) << report.summary();
  }
}

TEST_F(InteropTest, CombineWritesGlbFromGltfAndRefusesBvhOutput) {
  const fs::path wave = test::sourceDir() / "samples/wave.gltf";
  ASSERT_EQ(
      run(quoted(wave) + " --combine --format glb -e sad -q -o " + quoted(scratch_)).exit_code, 0);
  EXPECT_EQ(clipNames(readOrFail(scratch_ / "wave.emotions.glb")).size(), 2U);
  const test::CliResult bvh = run(quoted(wave) + " --combine --format bvh -o " + quoted(scratch_));
  EXPECT_EQ(bvh.exit_code, 1);
  EXPECT_NE(bvh.err.find("--combine"), std::string::npos) << bvh.err;
}

// A neutral BVH output gives the input back (in the turned frame for a Z-up file).
TEST_F(InteropTest, NeutralBvhOutputRoundTrips) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  std::vector<fs::path> inputs = test::filesUnder(test::sharedData("bvh"), {".bvh"});
  inputs.push_back(test::sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh"));
  inputs.push_back(test::sourceDir() / "samples/walk.bvh");
  std::string list;
  for (const fs::path& input : inputs) {
    list += quoted(input) + " ";
  }
  ASSERT_EQ(run(list + "--format bvh -e neutral -q -o " + quoted(scratch_)).exit_code, 0);
  for (const fs::path& input : inputs) {
    MotionFile before = readOrFail(input);
    (void)turnUpright(before, UpAxis::detect, {});
    const MotionFile after = readOrFail(scratch_ / (input.stem().string() + ".neutral.bvh"));
    expectSameLocals(before.clips.front(), after.clips.front(), 1e-4F, input.string());
  }
}

// angry, sad and happy as BVH equal the glTF variants' joint transforms.
TEST_F(InteropTest, BvhVariantsEqualTheGltfVariants) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  const std::vector<fs::path> inputs = {
      test::sharedData("bandai-namco/calibration/dataset-1_walk_normal_001.bvh"),
      test::sharedData("gltf/CesiumMan/CesiumMan.gltf")};
  std::string list;
  for (const fs::path& input : inputs) {
    list += quoted(input) + " ";
  }
  ASSERT_EQ(
      run(list + "--format bvh -e angry,sad,happy -q -o " + quoted(scratch_ / "bvh")).exit_code, 0);
  ASSERT_EQ(
      run(list + "--format glb -e angry,sad,happy -q -o " + quoted(scratch_ / "glb")).exit_code, 0);
  for (const fs::path& input : inputs) {
    ReadOptions read;
    if (input.extension() != ".bvh") {
      read.bvh.scale_to_metres = 1.0; // written in the glTF's metres
    }
    for (const std::string emotion : {"angry", "sad", "happy"}) {
      const std::string stem = input.stem().string() + "." + emotion;
      const MotionFile bvh = readOrFail(scratch_ / "bvh" / (stem + ".bvh"), read);
      const MotionFile glb = readOrFail(scratch_ / "glb" / (stem + ".glb"));
      expectSamePose(bvh.clips.front(), glb.clips.front(), 1e-4F, stem);
    }
  }
}

} // namespace
} // namespace emotionize
