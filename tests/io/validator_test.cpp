// The Khronos glTF-Validator on what the writer produces from the shared data: BVH-derived
// files are clean (0 errors, 0 warnings), glTF-derived files add no error or warning that the
// input did not already have. Inputs' own problems are printed, not fixed: CesiumMan and
// RobotExpressive carry skin weights that do not sum to 1 (ACCESSOR_WEIGHTS_NON_NORMALIZED).

#include <fstream>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "io/gltf_source.hpp"
#include "support/conversion.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;
using test::ValidatorReport;

std::vector<fs::path> convertAll(const std::vector<fs::path>& inputs, const fs::path& folder,
                                 GltfContainer container) {
  std::vector<fs::path> outputs;
  for (const fs::path& input : inputs) {
    Result<MotionFile> motion = test::readMotion(input);
    EXPECT_TRUE(motion.ok()) << motion.error().message();
    if (!motion.ok()) {
      continue;
    }
    Result<fs::path> written = test::writeMotion(motion.value(), folder, container);
    EXPECT_TRUE(written.ok()) << written.error().message();
    if (written.ok()) {
      outputs.push_back(written.value());
    }
  }
  return outputs;
}

TEST(Validator, HarnessReportsAProblemInABrokenFile) {
  const ScratchFolder scratch("validator-broken");
  const fs::path broken = scratch.path() / "broken.gltf";
  std::ofstream(broken) << R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 3}]})";
  const ValidatorReport report = test::validateGltfFile(broken);
  ASSERT_TRUE(report.failure.empty()) << report.failure;
  EXPECT_GE(report.errors, 1);
  EXPECT_TRUE(report.problems().count("UNRESOLVED_REFERENCE at /nodes/0/mesh")) << report.summary();
}

TEST(Validator, BvhDerivedOutputsAreClean) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco");
  std::vector<fs::path> inputs = test::filesUnder(test::sharedData("bvh"), {".bvh"});
  const std::vector<fs::path> bandai = test::filesUnder(test::sharedData("bandai-namco"), {".bvh"});
  inputs.insert(inputs.end(), bandai.begin(), bandai.end());
  const ScratchFolder scratch("validator-bvh");
  std::vector<fs::path> outputs = convertAll(inputs, scratch.path(), GltfContainer::glb);
  ASSERT_EQ(outputs.size(), inputs.size());
  // One .gltf too: the embedded-buffer container must be just as clean.
  const ScratchFolder text("validator-bvh-text");
  const std::vector<fs::path> asText =
      convertAll({inputs.front()}, text.path(), GltfContainer::gltf);
  outputs.insert(outputs.end(), asText.begin(), asText.end());
  for (const ValidatorReport& report : test::validateGltfFiles(outputs)) {
    ASSERT_TRUE(report.failure.empty()) << report.failure;
    EXPECT_EQ(report.errors, 0) << report.summary();
    EXPECT_EQ(report.warnings, 0) << report.summary();
  }
}

// The samples authored here (samples/, no shared data needed) convert to clean files.
TEST(Validator, SampleOutputsAreClean) {
  const std::vector<fs::path> inputs =
      test::filesUnder(test::sourceDir() / "samples", {".bvh", ".gltf", ".glb"});
  ASSERT_GE(inputs.size(), 2U) << "samples/ should hold a BVH and a glTF clip";
  const ScratchFolder glb("validator-samples-glb");
  const ScratchFolder text("validator-samples-text");
  std::vector<fs::path> outputs = convertAll(inputs, glb.path(), GltfContainer::glb);
  const std::vector<fs::path> asText = convertAll(inputs, text.path(), GltfContainer::gltf);
  outputs.insert(outputs.end(), asText.begin(), asText.end());
  ASSERT_EQ(outputs.size(), 2 * inputs.size());
  for (const ValidatorReport& report : test::validateGltfFiles(outputs)) {
    ASSERT_TRUE(report.failure.empty()) << report.failure;
    EXPECT_EQ(report.errors, 0) << report.summary();
    EXPECT_EQ(report.warnings, 0) << report.summary();
  }
}

// Edge cases no shared file has: a single frame, a clip that never moves, several clips, the
// skeleton alone, two roots, and a source node with a `matrix` that gets animated.
TEST(Validator, SyntheticEdgeCasesAreClean) {
  Clip walk;
  walk.name = "walk";
  walk.fps = 30.0;
  walk.skeleton.add("hips", -1, Transform{{0.0F, 1.0F, 0.0F}});
  walk.skeleton.add("spine", 0, Transform{{0.0F, 0.3F, 0.0F}});
  walk.skeleton.add("head", 1, Transform{{0.0F, 0.4F, 0.0F}});
  walk.skeleton.add("leg", 0, Transform{{0.1F, -0.5F, 0.0F}});
  walk.resizeFrames(10);
  for (int k = 0; k < walk.frameCount(); ++k) {
    walk.local(k, 0).translation.z = 0.05F * static_cast<float>(k);
    walk.local(k, 3).rotation = glm::angleAxis(0.1F * static_cast<float>(k), glm::vec3(1, 0, 0));
  }
  Clip still = walk;
  still.name = "still";
  still.resizeFrames(4);
  Clip pose = walk;
  pose.name = "pose";
  pose.resizeFrames(1);
  pose.local(0, 1).rotation = glm::angleAxis(0.3F, glm::vec3(0, 0, 1));

  const ScratchFolder scratch("validator-synthetic");
  std::vector<fs::path> files;
  auto write = [&](const std::string& name, const std::vector<Clip>& clips,
                   const GltfSource* source, GltfWriteOptions options) {
    const fs::path out = scratch.path() / name;
    const Status status = writeGltf(out, clips, source, options);
    ASSERT_TRUE(status.ok()) << status.error().message();
    files.push_back(out);
  };
  write("all.glb", {walk, still, pose}, nullptr, {});
  write("all.gltf", {walk, still, pose}, nullptr, {GltfContainer::gltf, true, {}, {}});
  write("pose.glb", {pose}, nullptr, {});
  write("skeleton.glb", {walk}, nullptr, {GltfContainer::glb, false, {}, {}});
  Clip twoRoots = walk;
  twoRoots.skeleton.add("prop", -1, Transform{{1.0F, 0.0F, 0.0F}});
  twoRoots.skeleton.add("prop_tip", 4, Transform{{0.0F, 0.3F, 0.0F}});
  twoRoots.resizeFrames(walk.frameCount());
  for (int k = 0; k < walk.frameCount(); ++k) {
    for (int j = 0; j < walk.jointCount(); ++j) {
      twoRoots.local(k, j) = walk.local(k, j);
    }
  }
  write("two-roots.glb", {twoRoots}, nullptr, {});

  GltfSource source;
  source.model.asset.version = "2.0";
  source.model.nodes.resize(2);
  source.model.nodes[0].name = "root";
  source.model.nodes[0].matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1};
  source.model.nodes[0].children = {1};
  source.model.nodes[1].name = "tip";
  source.model.nodes[1].translation = {0.0, 1.0, 0.0};
  source.model.scenes.resize(1);
  source.model.scenes[0].nodes = {0};
  source.joint_node = {0, 1};
  source.node_joint = {0, 1};
  Clip swing;
  swing.name = "swing";
  swing.skeleton.add("root", -1, Transform{{0.0F, 2.0F, 0.0F}});
  swing.skeleton.add("tip", 0, Transform{{0.0F, 1.0F, 0.0F}});
  swing.resizeFrames(3);
  swing.local(2, 0).rotation = glm::angleAxis(0.5F, glm::vec3(0, 0, 1));
  write("matrix.glb", {swing}, &source, {});

  for (const ValidatorReport& report : test::validateGltfFiles(files)) {
    ASSERT_TRUE(report.failure.empty()) << report.failure;
    EXPECT_EQ(report.errors, 0) << report.summary();
    EXPECT_EQ(report.warnings, 0) << report.summary();
  }
}

// "CODE at /pointer" -> how often, for a readable account of an input's own problems.
std::string countByCode(const ValidatorReport& report) {
  std::map<std::string, int> counts;
  for (const test::ValidatorMessage& m : report.messages) {
    if (m.severity <= 1) {
      ++counts[(m.severity == 0 ? "error " : "warning ") + m.code];
    }
  }
  std::string out;
  for (const auto& [code, n] : counts) {
    out += " " + code + " x" + std::to_string(n);
  }
  return out.empty() ? " none" : out;
}

TEST(Validator, GltfDerivedOutputsAddNoProblem) {
  EMOTIONIZE_REQUIRE_SHARED("gltf");
  const std::vector<fs::path> inputs =
      test::filesUnder(test::sharedData("gltf"), {".gltf", ".glb"});
  ASSERT_EQ(inputs.size(), 6U);
  const ScratchFolder glb("validator-gltf-glb");
  const ScratchFolder text("validator-gltf-text");
  const std::vector<fs::path> asGlb = convertAll(inputs, glb.path(), GltfContainer::glb);
  const std::vector<fs::path> asText = convertAll(inputs, text.path(), GltfContainer::gltf);
  ASSERT_EQ(asGlb.size(), inputs.size());
  ASSERT_EQ(asText.size(), inputs.size());
  std::vector<fs::path> all = inputs;
  all.insert(all.end(), asGlb.begin(), asGlb.end());
  all.insert(all.end(), asText.begin(), asText.end());
  const std::vector<ValidatorReport> reports = test::validateGltfFiles(all);
  int inputsWithProblems = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const ValidatorReport& input = reports[i];
    ASSERT_TRUE(input.failure.empty()) << input.failure;
    std::cout << "[ input    ] " << inputs[i].filename().string() << ":" << countByCode(input)
              << "\n";
    inputsWithProblems += input.errors > 0 ? 1 : 0;
    const std::set<std::string> known = input.problems();
    for (const ValidatorReport* output :
         {&reports[inputs.size() + i], &reports[2 * inputs.size() + i]}) {
      for (const std::string& problem : output->problems()) {
        EXPECT_TRUE(known.count(problem)) << output->path << ": new problem " << problem << "\n"
                                          << output->summary();
      }
    }
  }
  // The shared data's two models with non-normalized skin weights are still reported as such.
  EXPECT_EQ(inputsWithProblems, 2);
}

} // namespace
} // namespace emotionize
