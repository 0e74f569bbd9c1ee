// Blender's own importers on our outputs: the BVH importer on --format bvh files (armature with
// one bone per joint, every frame), the glTF importer on two variants in one scene (actions and
// NLA tracks named apart). Skips with a message when Blender is not installed (scripts/install-deps
// installs it with python3-numpy, which its glTF importer needs).

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "io/motion_reader.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::quoted;

// What scripts/blender-import.py printed, or a document with "failure".
nlohmann::json importIntoBlender(const std::vector<fs::path>& files) {
  std::string command = "blender --background --factory-startup --python " +
                        quoted(test::sourceDir() / "scripts/blender-import.py") + " --";
  for (const fs::path& file : files) {
    command += " " + quoted(file);
  }
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  std::string output;
  char chunk[4096];
  for (size_t n = 0; pipe != nullptr && (n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0;) {
    output.append(chunk, n);
  }
  if (pipe != nullptr) {
    ::pclose(pipe);
  }
  const std::string marker = "EMOTIONIZE-IMPORT ";
  const size_t at = output.find(marker);
  if (at == std::string::npos) {
    return {{"failure", output}};
  }
  const size_t end = output.find('\n', at);
  return nlohmann::json::parse(output.substr(at + marker.size(), end - at - marker.size()));
}

class BlenderImportTest : public test::ScratchTest {
protected:
  void SetUp() override {
    if (std::system("command -v blender > /dev/null 2>&1") != 0) {
      GTEST_SKIP() << "Blender is not installed (scripts/install-deps installs it); skipping the "
                      "import test";
    }
    ScratchTest::SetUp();
  }
};

TEST_F(BlenderImportTest, BvhAndGltfOutputsImportWithTheirJointsFramesAndNames) {
  const fs::path walk = test::sourceDir() / "samples/walk.bvh";
  ASSERT_EQ(run(quoted(walk) + " -e sad --format bvh -q -o " + quoted(scratch_)).exit_code, 0);
  ASSERT_EQ(run(quoted(walk) + " -e sad,angry -q -o " + quoted(scratch_)).exit_code, 0);
  const nlohmann::json imported = importIntoBlender(
      {scratch_ / "walk.sad.bvh", scratch_ / "walk.sad.glb", scratch_ / "walk.angry.glb"});
  ASSERT_FALSE(imported.contains("failure")) << imported["failure"].get<std::string>();
  ASSERT_EQ(imported["files"].size(), 3U);
  for (const nlohmann::json& file : imported["files"]) {
    ASSERT_FALSE(file.contains("error")) << file.dump();
  }

  // BVH: one bone per joint that is no End Site, and every frame.
  Result<MotionFile> sad = readMotionFile(scratch_ / "walk.sad.bvh", {});
  ASSERT_TRUE(sad) << sad.error().message();
  const Clip& clip = sad->clips.front();
  std::set<std::string> joints;
  for (const std::string& name : clip.skeleton.names) {
    if (name.size() < 4 || name.substr(name.size() - 4) != "_end") {
      joints.insert(name);
    }
  }
  const nlohmann::json& bvh = imported["files"][0];
  ASSERT_EQ(bvh["armatures"].size(), 1U) << bvh.dump();
  const std::vector<std::string> bones = bvh["armatures"][0]["bones"];
  EXPECT_EQ(std::set<std::string>(bones.begin(), bones.end()), joints);
  ASSERT_EQ(bvh["actions"].size(), 1U) << bvh.dump();
  EXPECT_EQ(bvh["actions"][0]["frame_end"].get<double>() -
                bvh["actions"][0]["frame_start"].get<double>() + 1.0,
            clip.frameCount());
  EXPECT_EQ(bvh["scene_fps"].get<int>(), static_cast<int>(clip.fps));

  // glTF: the two variants' tracks and actions are told apart by name in one scene.
  std::set<std::string> tracks;
  for (int f = 1; f <= 2; ++f) {
    for (const std::string track : imported["files"][f]["nla_tracks"]) {
      tracks.insert(track);
    }
  }
  EXPECT_EQ(tracks, (std::set<std::string>{"walk_sad", "walk_angry"}));
  const std::string sadAction = imported["files"][1]["actions"][0]["name"];
  const std::string angryAction = imported["files"][2]["actions"][0]["name"];
  EXPECT_EQ(sadAction.rfind("walk_sad", 0), 0U) << sadAction;
  EXPECT_EQ(angryAction.rfind("walk_angry", 0), 0U) << angryAction;
}

} // namespace
} // namespace emotionize
