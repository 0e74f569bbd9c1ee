// The Khronos glTF-Validator on what the writer produces from the shared data: BVH-derived
// files are clean (0 errors, 0 warnings), glTF-derived files add no error or warning that the
// input did not already have. Inputs' own problems are printed, not fixed: CesiumMan and
// RobotExpressive carry skin weights that do not sum to 1 (ACCESSOR_WEIGHTS_NON_NORMALIZED).

#include <fstream>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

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
