// The glTF reader on the shared models and on small generated files with known values
// (tests/data/gltf/good, written by scripts/make-gltf-test-files.py).

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "io/gltf_reader.hpp"
#include "io/gltf_source.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

using test::sharedData;
using test::testData;

MotionFile load(const std::filesystem::path& path) {
  Result<MotionFile> file = readGltf(path);
  EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message());
  return file.ok() ? std::move(file).value() : MotionFile{};
}

glm::quat aboutAxis(float degrees, const glm::vec3& axis) {
  return glm::angleAxis(glm::radians(degrees), axis);
}

// Same rotation (q or -q), compared by components: acos near 1 is too coarse in float.
void expectSameRotation(const glm::quat& actual, const glm::quat& expected,
                        float tolerance = 1e-5F) {
  const glm::quat aligned = alignHemisphere(actual, expected);
  EXPECT_NEAR(aligned.w, expected.w, tolerance);
  EXPECT_NEAR(aligned.x, expected.x, tolerance);
  EXPECT_NEAR(aligned.y, expected.y, tolerance);
  EXPECT_NEAR(aligned.z, expected.z, tolerance);
}

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-6F) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

struct SharedModel {
  const char* path;
  std::vector<std::string> clips;
};

TEST(GltfReader, EverySharedModelLoadsWithItsClips) {
  const std::vector<SharedModel> models = {
      {"gltf/CesiumMan/CesiumMan.gltf", {"animation0"}},
      {"gltf/RiggedFigure/RiggedFigure.gltf", {"animation0"}},
      {"gltf/RiggedSimple/RiggedSimple.gltf", {"animation0"}},
      {"gltf/SimpleSkin/SimpleSkin.gltf", {"animation0"}},
      {"gltf/RobotExpressive/RobotExpressive.glb",
       {"Dance", "Death", "Idle", "Jump", "No", "Punch", "Running", "Sitting", "Standing",
        "ThumbsUp", "Walking", "WalkJump", "Wave", "Yes"}},
      {"gltf/Fox/Fox.glb", {"Survey", "Walk", "Run"}},
  };
  for (const SharedModel& model : models) {
    EMOTIONIZE_REQUIRE_SHARED(model.path);
    SCOPED_TRACE(model.path);
    const MotionFile file = load(sharedData(model.path));
    ASSERT_NE(file.gltf, nullptr);
    ASSERT_EQ(file.clips.size(), model.clips.size());
    const std::size_t nodes = file.gltf->model.nodes.size();
    ASSERT_EQ(file.gltf->joint_node.size(), nodes);
    for (std::size_t j = 0; j < nodes; ++j) {
      EXPECT_EQ(file.gltf->node_joint[file.gltf->joint_node[j]], static_cast<int>(j));
    }
    for (std::size_t c = 0; c < file.clips.size(); ++c) {
      const Clip& clip = file.clips[c];
      EXPECT_EQ(clip.name, model.clips[c]);
      EXPECT_EQ(clip.jointCount(), static_cast<int>(nodes));
      EXPECT_GE(clip.fps, 1.0);
      EXPECT_LE(clip.fps, 120.0);
      EXPECT_GE(clip.frameCount(), 2);
      EXPECT_FALSE(clip.validate().has_value()) << *clip.validate();
    }
    EXPECT_EQ(file.notes.size(), file.clips.size()); // one rate note per clip, no warnings
  }
}

TEST(GltfReader, UniformKeysAreKeptAtTheirRate) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  const MotionFile file = load(sharedData("gltf/CesiumMan/CesiumMan.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  EXPECT_DOUBLE_EQ(file.clips[0].fps, 24.0);
  EXPECT_EQ(file.clips[0].frameCount(), 49); // 49 keys over 0..2 s
  EXPECT_EQ(file.notes[0], "animations[0] 'animation0': smallest key interval 0.0416601 s; "
                           "sampled at 24 fps, every key kept exactly");
}

TEST(GltfReader, KeysOffTheBaseGridUseAFinerGrid) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/Fox/Fox.glb");
  // Fox's Run is keyed at 24 fps but shifted by 1/120 s from 0.8667 s on.
  const MotionFile file = load(sharedData("gltf/Fox/Fox.glb"));
  ASSERT_EQ(file.clips.size(), 3U);
  EXPECT_DOUBLE_EQ(file.clips[1].fps, 24.0);
  EXPECT_DOUBLE_EQ(file.clips[2].fps, 120.0);
  EXPECT_EQ(file.clips[2].frameCount(), 140); // 0 .. 1.1583 s
}

TEST(GltfReader, UniformKeysAtANonIntegerRateKeepTheirRate) {
  const MotionFile file = load(testData("gltf/good/non_integer_rate.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_NEAR(clip.fps, 1.0 / 0.03333, 1e-4); // 30.003, not the snapped 30
  ASSERT_EQ(clip.frameCount(), 125);
  // At 30 fps frame 100 would fall 0.33 ms after key 100, at x = 100.01.
  EXPECT_NEAR(clip.local(100, 0).translation.x, 100.0F, 1e-3F);
  EXPECT_NE(file.notes[0].find("every key kept exactly"), std::string::npos) << file.notes[0];
}

TEST(GltfReader, KeysOnNoGridAreResampledAtTheFinestSpacing) {
  const MotionFile file = load(testData("gltf/good/non_uniform.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_DOUBLE_EQ(clip.fps, 10.0);
  ASSERT_EQ(clip.frameCount(), 4); // 0 .. 0.3 s covers the last key at 0.2037 s
  EXPECT_NEAR(clip.local(2, 0).translation.x, 2.0F, 1e-5F);   // x = 10 t between the keys
  EXPECT_NEAR(clip.local(3, 0).translation.x, 2.037F, 1e-5F); // held after the last key
  EXPECT_EQ(file.notes[0], "animations[0] 'uneven': smallest key interval 0.1 s, not every key "
                           "falls on a sampling grid; resampled at 10 fps");
}

TEST(GltfReader, SharedTimesNotStartingAtZeroAreKept) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RiggedSimple/RiggedSimple.gltf");
  const MotionFile file = load(sharedData("gltf/RiggedSimple/RiggedSimple.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  EXPECT_NEAR(file.clips[0].start_time_s, 0.0416666, 1e-6);
  EXPECT_EQ(file.clips[0].frameCount(), 50);
}

// Reads float element `k` of an accessor straight from the buffer bytes.
std::vector<float> rawElement(const tinygltf::Model& model, int accessorIndex, std::size_t k,
                              int components) {
  const tinygltf::Accessor& accessor = model.accessors[accessorIndex];
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : 4U * components;
  const unsigned char* bytes =
      model.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset + k * stride;
  std::vector<float> out(static_cast<std::size_t>(components));
  std::memcpy(out.data(), bytes, out.size() * sizeof(float));
  return out;
}

TEST(GltfReader, KeyframeMatchesTheAccessorAndWorldTransformFollowsTheNodeTree) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  const MotionFile file = load(sharedData("gltf/CesiumMan/CesiumMan.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  const tinygltf::Model& model = file.gltf->model;
  const tinygltf::Animation& animation = model.animations[0];
  const tinygltf::AnimationChannel* channel = nullptr;
  for (const tinygltf::AnimationChannel& c : animation.channels) {
    if (c.target_path == "rotation") {
      channel = &c; // the last one: a node several parents below the root
    }
  }
  ASSERT_NE(channel, nullptr);
  const tinygltf::AnimationSampler& sampler = animation.samplers[channel->sampler];
  constexpr std::size_t kKey = 20;
  const float time = rawElement(model, sampler.input, kKey, 1)[0];
  const std::vector<float> xyzw = rawElement(model, sampler.output, kKey, 4);
  const int frame = static_cast<int>(std::lround((time - clip.start_time_s) * clip.fps));
  EXPECT_NEAR(clip.timeOf(frame), time, 1e-6);

  const int joint = file.gltf->node_joint[channel->target_node];
  const glm::quat expected = glm::normalize(quatFromXyzw({xyzw[0], xyzw[1], xyzw[2], xyzw[3]}));
  expectSameRotation(clip.local(frame, joint).rotation, expected);

  // World transform: compose the clip's locals along the document's own parent chain.
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    for (const int child : model.nodes[n].children) {
      parent[child] = static_cast<int>(n);
    }
  }
  Transform world = clip.local(frame, joint);
  int ancestors = 0;
  for (int n = parent[channel->target_node]; n != -1; n = parent[n], ++ancestors) {
    world = clip.local(frame, file.gltf->node_joint[n]) * world;
  }
  EXPECT_EQ(ancestors, 6);
  const std::vector<Transform> pose = modelPose(clip, frame);
  expectVec3(pose[joint].translation, world.translation, 1e-6F);
  expectSameRotation(pose[joint].rotation, world.rotation);
}

TEST(GltfReader, StepHoldsTheLastKey) {
  const MotionFile file = load(testData("gltf/good/step.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_EQ(clip.name, "steps");
  EXPECT_DOUBLE_EQ(clip.fps, 4.0); // from the rotation keyed every 0.25 s
  ASSERT_EQ(clip.frameCount(), 5);
  const int arm = clip.skeleton.find("arm");
  const glm::vec3 expected[] = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  for (int k = 0; k < 5; ++k) {
    expectVec3(clip.local(k, arm).translation, expected[k]);
  }
  expectSameRotation(clip.local(1, 0).rotation, aboutAxis(30.0F, {0, 1, 0}));
}

TEST(GltfReader, BinaryContainerReadsTheSameClip) {
  const MotionFile text = load(testData("gltf/good/step.gltf"));
  const MotionFile binary = load(testData("gltf/good/step.glb"));
  ASSERT_NE(binary.gltf, nullptr);
  EXPECT_TRUE(binary.gltf->binary);
  EXPECT_EQ(binary.format, MotionFormat::glb);
  ASSERT_EQ(binary.clips.size(), 1U);
  ASSERT_EQ(binary.clips[0].frames.size(), text.clips[0].frames.size());
  for (std::size_t i = 0; i < text.clips[0].frames.size(); ++i) {
    expectVec3(binary.clips[0].frames[i].translation, text.clips[0].frames[i].translation);
  }
}

TEST(GltfReader, ContainerIsToldByTheBytesNotTheName) {
  const MotionFile file = load(testData("gltf/good/glb_named_gltf.gltf"));
  ASSERT_NE(file.gltf, nullptr);
  EXPECT_TRUE(file.gltf->binary);
  EXPECT_EQ(file.format, MotionFormat::glb);
  EXPECT_EQ(file.clips.size(), 1U);
}

TEST(GltfReader, SingleKeyGivesOneFrameAtThatTime) {
  const MotionFile file = load(testData("gltf/good/single_key.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  ASSERT_EQ(clip.frameCount(), 1);
  EXPECT_DOUBLE_EQ(clip.start_time_s, 0.25);
  expectVec3(clip.local(0, 0).translation, {1, 2, 3});
  EXPECT_EQ(file.notes[0],
            "animations[0] 'pose': no two keys to learn a rate from; sampled at 30 fps");
}

TEST(GltfReader, CubicSplineUsesTangentsScaledByTheKeyInterval) {
  const MotionFile file = load(testData("gltf/good/cubic.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_DOUBLE_EQ(clip.fps, 2.0);
  ASSERT_EQ(clip.frameCount(), 5);
  const int arm = clip.skeleton.find("arm");
  // Keys at 0 and 2 s, values 0 and 1, out-tangent 3 at the first key: with s = t / 2,
  // p = (s^3 - 2s^2 + s) * 2 * 3 + (-2s^3 + 3s^2).
  const float expected[] = {0.0F, 1.0F, 1.25F, 1.125F, 1.0F};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(clip.local(k, arm).translation.x, expected[k], 1e-6F) << "frame " << k;
  }
  // Zero tangents between 0 and 90 degrees: the midpoint is 45 degrees, normalized.
  const glm::quat mid = clip.local(2, clip.skeleton.find("hand")).rotation;
  EXPECT_NEAR(glm::length(mid), 1.0F, 1e-6F);
  expectSameRotation(mid, aboutAxis(45.0F, {0, 1, 0}));
}

TEST(GltfReader, NormalizedIntegerRotationsDecodePerTheSpec) {
  const MotionFile file = load(testData("gltf/good/normalized_rotation.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  ASSERT_EQ(clip.frameCount(), 2);
  const int hips = clip.skeleton.find("hips");
  const int arm = clip.skeleton.find("arm");
  expectSameRotation(clip.local(1, hips).rotation, aboutAxis(90.0F, {0, 1, 0}));
  // BYTE -128 is -1, not -128 / 127: exactly -90 degrees about Y.
  expectSameRotation(clip.local(1, arm).rotation, aboutAxis(-90.0F, {0, 1, 0}));
  expectSameRotation(clip.local(0, arm).rotation, glm::quat(1, 0, 0, 0));
}

TEST(GltfReader, SparseAccessorsReplaceTheirElements) {
  const MotionFile file = load(testData("gltf/good/sparse.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  ASSERT_EQ(clip.frameCount(), 3);
  const int arm = clip.skeleton.find("arm");
  const int hand = clip.skeleton.find("hand");
  expectVec3(clip.local(0, arm).translation, {0, 0, 0});
  expectVec3(clip.local(2, arm).translation, {5, 6, 7});  // over a zero bufferView
  expectVec3(clip.local(1, hand).translation, {1, 2, 3}); // without a bufferView
  expectVec3(clip.local(2, hand).translation, {0, 0, 0});
}

TEST(GltfReader, ByteStrideAndAccessorOffsetAreHonoured) {
  const MotionFile file = load(testData("gltf/good/strided.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_DOUBLE_EQ(clip.fps, 2.0);
  ASSERT_EQ(clip.frameCount(), 3);
  const int arm = clip.skeleton.find("arm");
  expectVec3(clip.local(0, arm).translation, {1, 2, 3});
  expectVec3(clip.local(1, arm).translation, {4, 5, 6});
  expectVec3(clip.local(2, arm).translation, {7, 8, 9});
}

TEST(GltfReader, TimesNotStartingAtZeroKeepTheirStart) {
  const MotionFile file = load(testData("gltf/good/late_start.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Clip& clip = file.clips[0];
  EXPECT_EQ(clip.name, "animation0");
  EXPECT_DOUBLE_EQ(clip.start_time_s, 1.5);
  EXPECT_DOUBLE_EQ(clip.fps, 2.0);
  ASSERT_EQ(clip.frameCount(), 3);
  expectVec3(clip.local(1, 0).translation, {1, 0, 0});
}

TEST(GltfReader, SkeletonOrdersParentsFirstAndMakesNamesUnique) {
  const MotionFile file = load(testData("gltf/good/hierarchy.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  const Skeleton& skeleton = file.clips[0].skeleton;
  // Nodes: 0 "leaf" (child of 2), 1 unnamed, 2 "twin" (child of 3), 3 "twin" with a matrix.
  EXPECT_EQ(skeleton.names, (std::vector<std::string>{"node1", "twin#3", "twin", "leaf"}));
  EXPECT_EQ(skeleton.parents, (std::vector<int>{-1, -1, 1, 2}));
  EXPECT_EQ(file.gltf->joint_node, (std::vector<int>{1, 3, 2, 0}));
  EXPECT_EQ(file.gltf->node_joint, (std::vector<int>{3, 0, 2, 1}));
  const Transform& matrixRest = skeleton.rest[1];
  expectVec3(matrixRest.translation, {1, 2, 3});
  expectVec3(matrixRest.scale, {2, 2, 2});
  expectSameRotation(matrixRest.rotation, aboutAxis(90.0F, {0, 0, 1}));
  // The channel targets node 0, which is joint 3; joints without channels hold their rest.
  const Clip& clip = file.clips[0];
  expectSameRotation(clip.local(1, 3).rotation, aboutAxis(45.0F, {0, 1, 0}));
  expectVec3(clip.local(1, 1).translation, {1, 2, 3});
}

TEST(GltfReader, ExternalBufferNextToTheFileIsRead) {
  const MotionFile file = load(testData("gltf/good/external.gltf"));
  ASSERT_EQ(file.clips.size(), 1U);
  ASSERT_EQ(file.clips[0].frameCount(), 3);
  expectVec3(file.clips[0].local(2, 1).translation, {2, 1, 0});
}

TEST(GltfReader, ImagesStayEncodedAndMorphChannelsStayInTheDocument) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/CesiumMan/CesiumMan.gltf");
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  const MotionFile cesium = load(sharedData("gltf/CesiumMan/CesiumMan.gltf"));
  ASSERT_NE(cesium.gltf, nullptr);
  ASSERT_EQ(cesium.gltf->model.images.size(), 1U);
  const tinygltf::Image& image = cesium.gltf->model.images[0];
  EXPECT_TRUE(image.as_is);
  EXPECT_EQ(image.width, -1); // never decoded
  ASSERT_GE(image.image.size(), 2U);
  EXPECT_EQ(image.image[0], 0xFF); // the JPEG's own first bytes
  EXPECT_EQ(image.image[1], 0xD8);

  const MotionFile robot = load(sharedData("gltf/RobotExpressive/RobotExpressive.glb"));
  ASSERT_NE(robot.gltf, nullptr);
  int weights = 0;
  for (const tinygltf::Animation& animation : robot.gltf->model.animations) {
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      weights += channel.target_path == "weights" ? 1 : 0;
    }
  }
  EXPECT_GT(weights, 0);
}

} // namespace
} // namespace emotionize
