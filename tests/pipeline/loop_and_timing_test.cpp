// Loops and the time warp's lurches on real clips, with the whole chain and the constraint pass
// as emotionize runs them (issue 12):
// - a looping input (first and last pose equal, root travel aside) comes back looping for every
//   shipped emotion at intensity 1 and 2: the output's seam is no larger than the source's;
// - on walks, the hips' peak horizontal speed stays within 1.5x the source's once the output's
//   own overall speed-up (its mean speed over the source's) is divided out: the warp no longer
//   fast-forwards the whole body where the main effector slows down.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/pose.hpp"
#include "emotion/library.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/motion_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "segment/loop.hpp"
#include "segment/segmenter.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

struct Variant {
  Clip clip;
  std::string where;
};

struct Input {
  Clip clip;
  HumanoidMapping mapping;
  Segmentation segmentation;
};

Input prepare(const Clip& clip) {
  Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  EXPECT_TRUE(mapping.ok()) << mapping.error().message();
  Segmentation segmentation = segmentClip(clip, *mapping, {});
  return {clip, *mapping, segmentation};
}

std::vector<Clip> readClips(const std::filesystem::path& path) {
  Result<MotionFile> file = readMotionFile(path, {});
  EXPECT_TRUE(file.ok()) << file.error().message();
  return file.ok() ? file->clips : std::vector<Clip>{};
}

// Every shipped emotion at intensity 1 and 2, constraints applied, as the pipeline runs them.
std::vector<Variant> variants(const Input& in, const std::string& name) {
  std::vector<Variant> out;
  for (const char* emotion : {"angry", "sad", "happy"}) {
    const Result<EmotionProfile> profile = loadEmotion(emotion);
    EXPECT_TRUE(profile.ok()) << profile.error().message();
    for (const double intensity : {1.0, 2.0}) {
      ChainOptions options;
      options.intensity = intensity;
      const Result<PreparedClip> input = prepareClip(in.clip, in.mapping, in.segmentation);
      EXPECT_TRUE(input.ok()) << input.error().message();
      Result<EmotionResult> result = applyEmotion(*input, *profile, options);
      EXPECT_TRUE(result.ok()) << result.error().message();
      applyConstraints(result->clip, in.clip, result->warp, in.mapping, in.segmentation, {},
                       result->stride);
      out.push_back({std::move(result->clip),
                     name + " " + emotion + " x" + std::to_string(static_cast<int>(intensity))});
    }
  }
  return out;
}

// The largest distance between a joint's model-space positions in the first and last frames,
// once the hips' horizontal travel is taken out of the last (root travel aside).
double seam(const Clip& clip, int hips) {
  const std::vector<Transform> first = modelPose(clip, 0);
  const std::vector<Transform> last = modelPose(clip, clip.frameCount() - 1);
  glm::vec3 travel = last[hips].translation - first[hips].translation;
  travel.y = 0.0F;
  double worst = 0.0;
  for (size_t j = 0; j < first.size(); ++j) {
    worst = std::max(worst, static_cast<double>(
                                glm::length(last[j].translation - travel - first[j].translation)));
  }
  return worst;
}

void expectLoopKept(const std::filesystem::path& path, const std::string& clipName = "") {
  int loops = 0;
  for (const Clip& clip : readClips(path)) {
    if (!clipName.empty() && clip.name != clipName) {
      continue;
    }
    const Input in = prepare(clip);
    if (!in.segmentation.loops) {
      continue;
    }
    ++loops;
    const int hips = in.mapping.joint(Role::hips);
    const double source = seam(in.clip, hips);
    const double tolerance = 1e-3 * in.mapping.frame.height_m; // 1.7 mm on a 1.7 m body
    for (const Variant& v : variants(in, path.filename().string() + " " + clip.name)) {
      EXPECT_LE(seam(v.clip, hips), source + tolerance) << v.where << ": source seam " << source;
    }
  }
  EXPECT_GT(loops, 0) << path << " holds no looping clip";
}

TEST(Loops, SampleWalkStaysALoop) {
  expectLoopKept(test::sourceDir() / "samples/walk.bvh");
}

TEST(Loops, CesiumManStaysALoop) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  expectLoopKept(test::sharedData("gltf/CesiumMan/CesiumMan.gltf"));
}

TEST(Loops, RobotExpressiveLoopsStayLoops) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  // Dance closes only to within 3.7 degrees of the head's turn; the others exactly.
  expectLoopKept(test::sharedData("gltf/RobotExpressive/RobotExpressive.glb"), "Dance");
  expectLoopKept(test::sharedData("gltf/RobotExpressive/RobotExpressive.glb"));
}

// The hips' horizontal speed at every frame (one-sided at the first), metres per second.
std::vector<double> hipsSpeed(const Clip& clip, int hips) {
  std::vector<double> speed(static_cast<size_t>(clip.frameCount()), 0.0);
  glm::vec3 previous = modelPose(clip, 0)[hips].translation;
  for (int k = 1; k < clip.frameCount(); ++k) {
    const glm::vec3 position = jointModel(clip.skeleton, framePose(clip, k), hips).translation;
    glm::vec3 step = position - previous;
    step.y = 0.0F;
    speed[k] = glm::length(step) * clip.fps;
    previous = position;
  }
  speed[0] = speed.size() > 1 ? speed[1] : 0.0;
  return speed;
}

double peakOverMean(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) {
    sum += x;
  }
  return *std::max_element(v.begin(), v.end()) / (sum / static_cast<double>(v.size()));
}

void expectNoHipsLurch(const std::string& relative) {
  const std::vector<Clip> clips = readClips(test::sharedData(relative));
  ASSERT_FALSE(clips.empty());
  const Input in = prepare(clips.front());
  const int hips = in.mapping.joint(Role::hips);
  const double source = peakOverMean(hipsSpeed(in.clip, hips));
  for (const Variant& v : variants(in, relative)) {
    EXPECT_LE(peakOverMean(hipsSpeed(v.clip, hips)) / source, 1.5) << v.where;
  }
}

TEST(HipsLurch, CalibrationWalk) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
  expectNoHipsLurch("bandai-namco/calibration/dataset-1_walk_normal_001.bvh");
}

TEST(HipsLurch, BatchWalks) {
  for (const char* walk : {"bandai-namco/neutral-batch/dataset-2_walk_normal_001.bvh",
                           "bandai-namco/neutral-batch/dataset-2_walk-turn-left_normal_001.bvh"}) {
    EMOTIONIZE_REQUIRE_SHARED(walk);
    expectNoHipsLurch(walk);
  }
}

TEST(HipsLurch, CalibrationRun) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco/calibration/dataset-1_run_normal_001.bvh");
  expectNoHipsLurch("bandai-namco/calibration/dataset-1_run_normal_001.bvh");
}

} // namespace
} // namespace emotionize
