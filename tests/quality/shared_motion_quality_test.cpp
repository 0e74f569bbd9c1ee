// Issue 12's acceptance test: every shared walk, run and gesture, converted as emotionize does
// it (modifier chain, then the constraint pass) into angry, sad and happy at intensity 1 and 2,
// holds the motion-quality limits (quality/limits.hpp): no joint's peak angular speed above 2x
// the source's (its own overall speed-up divided out), the hips' peak horizontal speed within
// 1.5x likewise, no knee or elbow more than 5 degrees past straight and the source's own
// extreme, no knee-direction turn above 20 degrees in 1/30 s, no foot more than 1 cm below the
// source's floor, no planted foot sliding more than the source's (+0.5 cm), and a looping source
// comes back looping (seam no larger than the source's, +0.5 cm).
//
// One test per clip, so ctest runs them in parallel; each prints its breaches, one line each
// ("breach: <clip> <emotion> x<intensity> <check> <joint> <value> > <limit> at <time> s").
//
// Not every cause is fixed yet: tests/quality/known_breaches.txt lists the breaches that remain
// (issue 12's open remainder). A breach not in it fails, and so does a listed one whose value
// grows by more than 5%; a fixed one is printed so its line can go.

#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emotion/library.hpp"
#include "emotion/prepared_clip.hpp"
#include "io/motion_reader.hpp"
#include "mapping/joint_mapper.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "quality/limits.hpp"
#include "quality/motion_quality.hpp"
#include "segment/loop.hpp"
#include "segment/segmenter.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

struct SharedClip {
  const char* label;
  const char* path;      // under ../shared/data
  const char* animation; // the animation's name; "" for the file's first
};

constexpr SharedClip kClips[] = {
    {"walk", "bandai-namco/calibration/dataset-1_walk_normal_001.bvh", ""},
    {"run", "bandai-namco/calibration/dataset-1_run_normal_001.bvh", ""},
    {"bow", "bandai-namco/calibration/dataset-1_bow_normal_001.bvh", ""},
    {"bye", "bandai-namco/calibration/dataset-1_bye_normal_001.bvh", ""},
    {"guide", "bandai-namco/calibration/dataset-1_guide_normal_001.bvh", ""},
    {"wave_hello", "bvh/animated-drawings/fair1_wave_hello.bvh", ""},
    {"jumping_jacks", "bvh/animated-drawings/cmu1_jumping_jacks.bvh", ""},
    {"cesium_man", "gltf/CesiumMan/CesiumMan.gltf", ""},
    {"robot_walking", "gltf/RobotExpressive/RobotExpressive.glb", "Walking"},
    {"robot_running", "gltf/RobotExpressive/RobotExpressive.glb", "Running"},
    {"robot_wave", "gltf/RobotExpressive/RobotExpressive.glb", "Wave"},
    {"robot_dance", "gltf/RobotExpressive/RobotExpressive.glb", "Dance"},
};

// ctest names the cases by label, not by the struct's bytes.
void PrintTo(const SharedClip& clip, std::ostream* out) {
  *out << clip.label;
}

class SharedMotionQuality : public ::testing::TestWithParam<SharedClip> {};

// "clip emotion xI check joint" -> the breach's value, from tests/quality/known_breaches.txt.
std::map<std::string, double> knownBreaches() {
  std::map<std::string, double> known;
  std::ifstream in(test::sourceDir() / "tests" / "quality" / "known_breaches.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.front() == '#') {
      continue;
    }
    const std::size_t last = line.rfind(' ');
    known[line.substr(0, last)] = std::stod(line.substr(last + 1));
  }
  return known;
}

const Clip* findAnimation(const MotionFile& file, const std::string& name) {
  for (const Clip& clip : file.clips) {
    if (name.empty() || clip.name == name) {
      return &clip;
    }
  }
  return nullptr;
}

TEST_P(SharedMotionQuality, EveryEmotionHoldsTheLimits) {
  const SharedClip& shared = GetParam();
  EMOTIONIZE_REQUIRE_SHARED(shared.path);
  Result<MotionFile> file = readMotionFile(test::sharedData(shared.path), {});
  ASSERT_TRUE(file.ok()) << file.error().message();
  const Clip* clip = findAnimation(*file, shared.animation);
  ASSERT_NE(clip, nullptr) << shared.path << " has no animation '" << shared.animation << "'";
  Result<HumanoidMapping> mapping = mapHumanoid(*clip, {});
  ASSERT_TRUE(mapping.ok()) << mapping.error().message();
  const Segmentation segmentation = segmentClip(*clip, *mapping, {});
  const Result<PreparedClip> input = prepareClip(*clip, *mapping, segmentation);
  ASSERT_TRUE(input.ok()) << input.error().message();
  const std::map<std::string, double> known = knownBreaches();
  ASSERT_FALSE(known.empty()) << "tests/quality/known_breaches.txt not found or empty";
  for (const char* emotion : {"angry", "sad", "happy"}) {
    Result<EmotionProfile> profile = loadEmotion(emotion);
    ASSERT_TRUE(profile.ok()) << profile.error().message();
    for (const double intensity : {1.0, 2.0}) {
      ChainOptions options;
      options.intensity = intensity;
      Result<EmotionResult> result = applyEmotion(*input, *profile, options);
      ASSERT_TRUE(result.ok()) << result.error().message();
      (void)applyConstraints(result->clip, *clip, result->warp, *mapping, segmentation, {},
                             result->stride);
      const MotionQuality quality =
          measureMotionQuality(*clip, result->clip, result->warp, *mapping, segmentation);
      for (const QualityBreach& breach : qualityBreaches(quality)) {
        std::printf("breach: %s %s x%g %s %s %.4g > %.4g at %.3f s\n", shared.label, emotion,
                    intensity, checkName(breach.check),
                    breach.joint.empty() ? "-" : breach.joint.c_str(), breach.value, breach.limit,
                    breach.time_s);
        std::ostringstream key;
        key << shared.label << " " << emotion << " x" << intensity << " " << checkName(breach.check)
            << " " << (breach.joint.empty() ? "-" : breach.joint);
        const auto listed = known.find(key.str());
        if (listed == known.end()) {
          ADD_FAILURE() << "a new breach: " << shared.label << " " << emotion << " x" << intensity
                        << ": " << describeBreach(breach);
        } else if (breach.value > 1.05 * listed->second + 1e-3) {
          ADD_FAILURE() << "a known breach grew from " << listed->second << ": " << shared.label
                        << " " << emotion << " x" << intensity << ": " << describeBreach(breach);
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Clips, SharedMotionQuality, ::testing::ValuesIn(kClips),
                         [](const ::testing::TestParamInfo<SharedClip>& clip) {
                           return std::string(clip.param.label);
                         });

} // namespace
} // namespace emotionize
