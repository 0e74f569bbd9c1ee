// The glTF writer on clips built in code: document structure, pruning, the time accessor,
// quaternions, containers, errors, and never overwriting an input.

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "io/atomic_file.hpp"
#include "io/body_mesh.hpp"
#include "io/gltf_source.hpp"
#include "io/gltf_writer.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

// root (moves), spine (bends), head (never moves): 5 frames at 10 fps starting at 1.5 s.
Clip threeJointClip() {
  Clip clip;
  clip.name = "nod";
  clip.fps = 10.0;
  clip.start_time_s = 1.5;
  clip.skeleton.add("root", -1, Transform{{0.0F, 1.0F, 0.0F}});
  clip.skeleton.add("spine", 0, Transform{{0.0F, 0.5F, 0.0F}});
  clip.skeleton.add("head", 1, Transform{{0.0F, 0.3F, 0.0F}});
  clip.resizeFrames(5);
  for (int k = 0; k < 5; ++k) {
    clip.local(k, 0).translation.z = 0.1F * static_cast<float>(k);
    clip.local(k, 1).rotation = glm::angleAxis(0.2F * static_cast<float>(k), glm::vec3(1, 0, 0));
  }
  return clip;
}

tinygltf::Model parse(const std::vector<unsigned char>& bytes) {
  tinygltf::TinyGLTF loader;
  // Test images are not real pictures: leave them undecoded.
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int,
                           const unsigned char*, int, void*) { return true; },
                        nullptr);
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                       static_cast<unsigned>(bytes.size()))
                         : loader.LoadASCIIFromString(&model, &err, &warn,
                                                      reinterpret_cast<const char*>(bytes.data()),
                                                      static_cast<unsigned>(bytes.size()), "");
  EXPECT_TRUE(ok) << err;
  return model;
}

std::vector<float> floats(const tinygltf::Model& model, int accessorIndex) {
  const tinygltf::Accessor& accessor = model.accessors[accessorIndex];
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  EXPECT_EQ(accessor.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(view.byteStride, 0U) << "animation buffer views carry no byteStride";
  const size_t n = accessor.count * tinygltf::GetNumComponentsInType(accessor.type);
  std::vector<float> out(n);
  std::memcpy(out.data(),
              model.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset,
              n * sizeof(float));
  return out;
}

Result<tinygltf::Model> encodeAndParse(const std::vector<Clip>& clips,
                                       const GltfWriteOptions& options = {}) {
  Result<std::vector<unsigned char>> bytes = encodeGltf(clips, nullptr, options);
  if (!bytes.ok()) {
    return bytes.error();
  }
  return parse(bytes.value());
}

TEST(GltfWriter, SkeletonDocumentHasANodePerJointPlusTheBody) {
  const Result<tinygltf::Model> model = encodeAndParse({threeJointClip()});
  ASSERT_TRUE(model.ok()) << model.error().message();
  ASSERT_EQ(model->nodes.size(), 4U);
  EXPECT_EQ(model->nodes[0].name, "root");
  EXPECT_EQ(model->nodes[2].name, "head");
  EXPECT_EQ(model->nodes[0].children, std::vector<int>{1});
  ASSERT_EQ(model->skins.size(), 1U);
  EXPECT_EQ(model->skins[0].joints, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(model->meshes.size(), 1U);
  EXPECT_EQ(model->nodes[3].mesh, 0);
  EXPECT_EQ(model->nodes[3].skin, 0);
  EXPECT_TRUE(model->nodes[3].translation.empty() && model->nodes[3].matrix.empty());
  EXPECT_EQ(model->scenes[0].nodes, (std::vector<int>{0, 3}));
}

TEST(GltfWriter, InverseBindMatricesUndoTheRestPose) {
  const Result<tinygltf::Model> model = encodeAndParse({threeJointClip()});
  ASSERT_TRUE(model.ok()) << model.error().message();
  const std::vector<float> ibm = floats(*model, model->skins[0].inverseBindMatrices);
  ASSERT_EQ(ibm.size(), 3U * 16U);
  // head rests at y = 1.0 + 0.5 + 0.3 in model space: its inverse bind moves it back down.
  EXPECT_NEAR(ibm[2 * 16 + 13], -1.8F, 1e-6F);
  EXPECT_EQ(ibm[2 * 16 + 15], 1.0F);
}

TEST(GltfWriter, EachRootGetsItsOwnSkinAndBody) {
  Clip clip = threeJointClip();
  clip.skeleton.add("prop", -1, Transform{{1.0F, 0.0F, 0.0F}});
  clip.skeleton.add("prop_tip", 3, Transform{{0.0F, 0.2F, 0.0F}});
  clip.resizeFrames(5);
  const Clip original = threeJointClip();
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < 3; ++j) {
      clip.local(k, j) = original.local(k, j);
    }
  }
  const Result<tinygltf::Model> model = encodeAndParse({clip});
  ASSERT_TRUE(model.ok()) << model.error().message();
  ASSERT_EQ(model->skins.size(), 2U);
  EXPECT_EQ(model->skins[0].joints, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(model->skins[1].joints, (std::vector<int>{3, 4}));
  EXPECT_EQ(model->skins[1].skeleton, 3);
  ASSERT_EQ(model->meshes.size(), 2U);
  EXPECT_EQ(model->nodes[6].skin, 1);
  EXPECT_EQ(model->scenes[0].nodes, (std::vector<int>{0, 3, 5, 6}));
}

TEST(GltfWriter, NoMeshOptionWritesTheSkeletonAlone) {
  const Result<tinygltf::Model> model =
      encodeAndParse({threeJointClip()}, {GltfContainer::glb, false, {}, {}});
  ASSERT_TRUE(model.ok()) << model.error().message();
  EXPECT_EQ(model->nodes.size(), 3U);
  EXPECT_TRUE(model->meshes.empty());
}

TEST(GltfWriter, ConstantTracksArePrunedAndMovingOnesKept) {
  const Result<tinygltf::Model> model = encodeAndParse({threeJointClip()});
  ASSERT_TRUE(model.ok()) << model.error().message();
  ASSERT_EQ(model->animations.size(), 1U);
  const tinygltf::Animation& animation = model->animations[0];
  EXPECT_EQ(animation.name, "nod");
  ASSERT_EQ(animation.channels.size(), 2U);
  EXPECT_EQ(animation.channels[0].target_node, 0);
  EXPECT_EQ(animation.channels[0].target_path, "translation");
  EXPECT_EQ(animation.channels[1].target_node, 1);
  EXPECT_EQ(animation.channels[1].target_path, "rotation");
  for (const tinygltf::AnimationSampler& sampler : animation.samplers) {
    EXPECT_EQ(sampler.interpolation, "LINEAR");
  }
}

// The pruning pass looks at all three paths at once and stops early: each path must still be
// kept exactly when some frame (here the last ones) leaves the rest by more than 1e-6.
TEST(GltfWriter, EachPathLeavingRestLateIsKeptWithItsValues) {
  Clip clip = threeJointClip();
  clip.local(4, 2).translation.x = 3e-6F;  // head: translation leaves at the last frame only
  clip.local(3, 2).scale.y = 1.0F + 3e-6F; // head: scale leaves at frame 3 only
  clip.local(2, 2).rotation = glm::angleAxis(1e-3F, glm::vec3(0, 0, 1)); // rotation at frame 2
  clip.local(4, 1).translation.y += 5e-7F; // spine: a translation within the tolerance
  const Result<tinygltf::Model> model = encodeAndParse({clip});
  ASSERT_TRUE(model.ok()) << model.error().message();
  const tinygltf::Animation& animation = model->animations[0];
  std::vector<std::pair<int, std::string>> targets;
  for (const tinygltf::AnimationChannel& channel : animation.channels) {
    targets.emplace_back(channel.target_node, channel.target_path);
  }
  EXPECT_EQ(
      targets,
      (std::vector<std::pair<int, std::string>>{
          {0, "translation"}, {1, "rotation"}, {2, "translation"}, {2, "rotation"}, {2, "scale"}}));
  ASSERT_EQ(animation.samplers.size(), 5U);
  const std::vector<float> translation = floats(*model, animation.samplers[2].output);
  const std::vector<float> scale = floats(*model, animation.samplers[4].output);
  ASSERT_EQ(translation.size(), 15U);
  ASSERT_EQ(scale.size(), 15U);
  for (int k = 0; k < 5; ++k) {
    const Transform& local = clip.local(k, 2);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(translation[k * 3 + c], local.translation[c]) << "frame " << k;
      EXPECT_EQ(scale[k * 3 + c], local.scale[c]) << "frame " << k;
    }
  }
}
TEST(GltfWriter, SamplersShareOneTimeAccessorWithMinMax) {
  const Result<tinygltf::Model> model = encodeAndParse({threeJointClip()});
  ASSERT_TRUE(model.ok()) << model.error().message();
  const tinygltf::Animation& animation = model->animations[0];
  const int input = animation.samplers[0].input;
  EXPECT_EQ(animation.samplers[1].input, input);
  const tinygltf::Accessor& times = model->accessors[input];
  ASSERT_EQ(times.minValues.size(), 1U);
  EXPECT_FLOAT_EQ(static_cast<float>(times.minValues[0]), 1.5F);
  EXPECT_FLOAT_EQ(static_cast<float>(times.maxValues[0]), 1.9F);
  const std::vector<float> values = floats(*model, input);
  ASSERT_EQ(values.size(), 5U);
  EXPECT_FLOAT_EQ(values[2], 1.7F);
}

TEST(GltfWriter, RotationsAreUnitQuaternionsInXyzwOrder) {
  Clip clip = threeJointClip();
  for (int k = 0; k < clip.frameCount(); ++k) {
    clip.local(k, 1).rotation *= 1.0000004F; // a hair off unit, as arithmetic leaves it
  }
  const Result<tinygltf::Model> model = encodeAndParse({clip});
  ASSERT_TRUE(model.ok()) << model.error().message();
  const std::vector<float> q = floats(*model, model->animations[0].samplers[1].output);
  ASSERT_EQ(q.size(), 5U * 4U);
  for (size_t k = 0; k < 5; ++k) {
    const float length = std::sqrt(q[k * 4] * q[k * 4] + q[k * 4 + 1] * q[k * 4 + 1] +
                                   q[k * 4 + 2] * q[k * 4 + 2] + q[k * 4 + 3] * q[k * 4 + 3]);
    EXPECT_NEAR(length, 1.0F, 1e-6F) << "key " << k;
  }
  EXPECT_NEAR(q[4 * 4 + 0], std::sin(0.4F), 1e-6F); // x of a rotation of 0.8 rad about X
  EXPECT_NEAR(q[4 * 4 + 3], std::cos(0.4F), 1e-6F); // w last
}

TEST(GltfWriter, AClipThatNeverMovesKeepsOneChannel) {
  Clip clip = threeJointClip();
  clip.resizeFrames(3);
  const Result<tinygltf::Model> model = encodeAndParse({clip});
  ASSERT_TRUE(model.ok()) << model.error().message();
  ASSERT_EQ(model->animations[0].channels.size(), 1U);
  EXPECT_EQ(model->animations[0].channels[0].target_path, "rotation");
}

TEST(GltfWriter, EveryClipBecomesAnAnimation) {
  Clip second = threeJointClip();
  second.name = "again";
  const Result<tinygltf::Model> model = encodeAndParse({threeJointClip(), second});
  ASSERT_TRUE(model.ok()) << model.error().message();
  ASSERT_EQ(model->animations.size(), 2U);
  EXPECT_EQ(model->animations[1].name, "again");
}

TEST(GltfWriter, GltfContainerEmbedsTheBufferAsDataUri) {
  Result<std::vector<unsigned char>> bytes =
      encodeGltf({threeJointClip()}, nullptr, {GltfContainer::gltf, true, {}, {}});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  const std::string text(bytes->begin(), bytes->end());
  EXPECT_EQ(text.front(), '{');
  EXPECT_NE(text.find("\"uri\": \"data:application/octet-stream;base64,"), std::string::npos);
  const tinygltf::Model model = parse(bytes.value());
  EXPECT_EQ(model.animations.size(), 1U);
}

TEST(GltfWriter, GlbContainerHasOneBinaryChunk) {
  Result<std::vector<unsigned char>> bytes = encodeGltf({threeJointClip()}, nullptr, {});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  ASSERT_GT(bytes->size(), 20U);
  EXPECT_EQ(std::memcmp(bytes->data(), "glTF", 4), 0);
  const tinygltf::Model model = parse(bytes.value());
  ASSERT_EQ(model.buffers.size(), 1U);
  EXPECT_TRUE(model.buffers[0].uri.empty());
}

TEST(GltfWriter, InvalidClipIsAnErrorNamingIt) {
  Clip clip = threeJointClip();
  clip.local(2, 1).rotation = glm::quat(2.0F, 0.0F, 0.0F, 0.0F);
  Result<std::vector<unsigned char>> bytes = encodeGltf({clip}, nullptr, {});
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error().where, "clip 0 'nod'");
  EXPECT_NE(bytes.error().what.find("frame 2, joint 'spine'"), std::string::npos);
}

TEST(GltfWriter, ClipsWithDifferentSkeletonsAreRefused) {
  Clip other = threeJointClip();
  other.skeleton.names[2] = "neck";
  Result<std::vector<unsigned char>> bytes = encodeGltf({threeJointClip(), other}, nullptr, {});
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error().where, "clip 1 'nod'");
}

TEST(GltfWriter, SourceClipWithWrongJointCountIsRefused) {
  GltfSource source;
  source.joint_node = {0, 1};
  source.node_joint = {0, 1};
  source.model.nodes.resize(2);
  Result<std::vector<unsigned char>> bytes = encodeGltf({threeJointClip()}, &source, {});
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(
      bytes.error().what.find("has 3 joints, expected one per node of the source document (2)"),
      std::string::npos);
}

TEST(GltfWriter, NameThatIsNotUtf8IsAnErrorNotAnException) {
  Clip clip = threeJointClip();
  clip.skeleton.names[2] = "head\xff";
  Result<std::vector<unsigned char>> bytes = encodeGltf({clip}, nullptr, {});
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(bytes.error().what.find("names must be UTF-8"), std::string::npos);
}

// Writing a document back over its own source replaces the animation data instead of piling
// it up: the second generation has exactly as many accessors and views as the first.
TEST(GltfWriter, RewritingASourceDropsTheReplacedAnimationData) {
  Result<std::vector<unsigned char>> first = encodeGltf({threeJointClip()}, nullptr, {});
  ASSERT_TRUE(first.ok()) << first.error().message();
  GltfSource source;
  source.model = parse(first.value());
  source.joint_node = {0, 1, 2, 3};
  source.node_joint = {0, 1, 2, 3};
  Clip clip = threeJointClip();
  clip.skeleton.add("body", -1, Transform{});
  clip.resizeFrames(5);
  const Clip original = threeJointClip();
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < 3; ++j) {
      clip.local(k, j) = original.local(k, j);
    }
  }
  Result<std::vector<unsigned char>> second = encodeGltf({clip}, &source, {});
  ASSERT_TRUE(second.ok()) << second.error().message();
  const tinygltf::Model model = parse(second.value());
  EXPECT_EQ(model.accessors.size(), source.model.accessors.size());
  EXPECT_EQ(model.bufferViews.size(), source.model.bufferViews.size());
  EXPECT_EQ(model.meshes.size(), 1U);
  EXPECT_EQ(model.animations[0].channels.size(), 2U);
  EXPECT_EQ(model.buffers.size(), 1U);
}

TEST(GltfWriter, NodeWithMatrixThatGetsAnimatedBecomesTrs) {
  GltfSource source;
  source.model.nodes.resize(1);
  source.model.nodes[0].name = "bone";
  source.model.nodes[0].matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1};
  source.model.scenes.resize(1);
  source.model.scenes[0].nodes = {0};
  source.joint_node = {0};
  source.node_joint = {0};
  Clip clip;
  clip.name = "slide";
  clip.skeleton.add("bone", -1, Transform{{2.0F, 0.0F, 0.0F}});
  clip.resizeFrames(2);
  clip.local(1, 0).translation.x = 3.0F;
  Result<std::vector<unsigned char>> bytes = encodeGltf({clip}, &source, {});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  const tinygltf::Model model = parse(bytes.value());
  EXPECT_TRUE(model.nodes[0].matrix.empty());
  EXPECT_EQ(model.nodes[0].translation, (std::vector<double>{2.0, 0.0, 0.0}));
  ASSERT_EQ(model.animations[0].channels.size(), 1U);
  EXPECT_EQ(model.animations[0].channels[0].target_path, "translation");
}

TEST(BodyMesh, OneCapsulePerBoneSkinnedToTheParentAlongTheBone) {
  const Clip clip = threeJointClip();
  const BodyMesh body = buildBodyMesh(clip.skeleton, std::span(&clip, 1));
  ASSERT_EQ(body.positions.size(), 2U * 14U); // root->spine and spine->head
  ASSERT_EQ(body.indices.size(), 2U * 24U * 3U);
  float low = 10.0F;
  float high = -10.0F;
  for (size_t v = 0; v < 14; ++v) {
    EXPECT_EQ(body.joints[v], 0) << "the root carries the root->spine bone";
    EXPECT_EQ(body.joints[14 + v], 1);
    EXPECT_NEAR(glm::length(body.normals[v]), 1.0F, 1e-6F);
    low = std::min(low, body.positions[v].y);
    high = std::max(high, body.positions[v].y);
  }
  EXPECT_FLOAT_EQ(low, 1.0F);  // from the root's rest position...
  EXPECT_FLOAT_EQ(high, 1.5F); // ...to the spine's
}

TEST(BodyMesh, ALinkWhoseOffsetMovesIsNoBone) {
  Clip clip = threeJointClip();
  clip.local(3, 1).translation.y += 0.2F; // spine slides away from the root: not rigid
  const BodyMesh body = buildBodyMesh(clip.skeleton, std::span(&clip, 1));
  ASSERT_EQ(body.positions.size(), 14U);
  EXPECT_EQ(body.joints[0], 1);
}

TEST(BodyMesh, KeptOffsetsSkipOnlyTheirJointsTest) {
  Clip clip = threeJointClip();
  clip.local(3, 1).translation.y += 0.2F; // spine slides: its link is no bone...
  const BodyMesh trusted =
      buildBodyMesh(clip.skeleton, std::span(&clip, 1), {}, {false, true, false});
  EXPECT_EQ(trusted.positions.size(), 2U * 14U) << "...unless the caller vouches for it";
  const BodyMesh tested =
      buildBodyMesh(clip.skeleton, std::span(&clip, 1), {}, {true, false, true});
  ASSERT_EQ(tested.positions.size(), 14U);
  EXPECT_EQ(tested.joints[0], 1);
}

// The writer vouches only for joints without a translation track: a link that slides keeps
// its translation track and gets no capsule, one that wobbles within the pruning tolerance does.
TEST(GltfWriter, BodyLeavesOutLinksWhoseTranslationTrackMoves) {
  const auto bodyVertices = [](const Clip& clip) {
    const Result<tinygltf::Model> model = encodeAndParse({clip});
    EXPECT_TRUE(model.ok()) << model.error().message();
    const tinygltf::Primitive& body = model->meshes.at(0).primitives.at(0);
    return model->accessors[body.attributes.at("POSITION")].count;
  };
  Clip slides = threeJointClip();
  slides.local(3, 1).translation.y += 0.2F;
  Clip wobbles = threeJointClip();
  wobbles.local(3, 1).translation.y += 5e-7F;
  EXPECT_EQ(bodyVertices(threeJointClip()), 2U * 14U);
  EXPECT_EQ(bodyVertices(slides), 14U);
  EXPECT_EQ(bodyVertices(wobbles), 2U * 14U);
}

TEST(BodyMesh, TrianglesFaceOutwards) {
  const Clip clip = threeJointClip();
  const BodyMesh body = buildBodyMesh(clip.skeleton, std::span(&clip, 1));
  for (size_t t = 0; t < body.indices.size(); t += 3) {
    const glm::vec3 a = body.positions[body.indices[t]];
    const glm::vec3 b = body.positions[body.indices[t + 1]];
    const glm::vec3 c = body.positions[body.indices[t + 2]];
    const glm::vec3 centre = (a + b + c) / 3.0F;
    const glm::vec3 radial = centre - glm::vec3(0.0F, centre.y, 0.0F); // bones lie on the y axis
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), radial), 0.0F) << "triangle " << t / 3;
  }
}

// A one-node source document with one image, as the reader hands it over.
GltfSource sourceWithImage(const tinygltf::Image& image) {
  GltfSource source;
  source.model.nodes.resize(1);
  source.model.nodes[0].name = "bone";
  source.model.scenes.resize(1);
  source.model.scenes[0].nodes = {0};
  source.model.images.push_back(image);
  source.joint_node = {0};
  source.node_joint = {0};
  return source;
}

Clip oneBoneClip() {
  Clip clip;
  clip.name = "turn";
  clip.skeleton.add("bone", -1, Transform{});
  clip.resizeFrames(2);
  clip.local(1, 0).rotation = glm::angleAxis(0.5F, glm::vec3(0, 1, 0));
  return clip;
}

// The reader keeps an image's encoded bytes (as_is); the writer moves them into a buffer view
// unchanged, whether they came from a data: URI or a file next to the input.
TEST(GltfWriter, ImageBytesSurviveInABufferView) {
  tinygltf::Image image;
  image.name = "skin";
  image.uri = "textures/skin.png"; // external: the output may go elsewhere, so it is embedded
  image.as_is = true;
  image.image = {0x89, 'P', 'N', 'G', 0, 1, 2, 3, 4};
  const GltfSource source = sourceWithImage(image);
  Result<std::vector<unsigned char>> bytes = encodeGltf({oneBoneClip()}, &source, {});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  const tinygltf::Model model = parse(bytes.value());
  ASSERT_EQ(model.images.size(), 1U);
  const tinygltf::Image& written = model.images[0];
  EXPECT_EQ(written.name, "skin");
  EXPECT_EQ(written.mimeType, "image/png");
  EXPECT_TRUE(written.uri.empty());
  ASSERT_GE(written.bufferView, 0);
  const tinygltf::BufferView& view = model.bufferViews[written.bufferView];
  const unsigned char* begin = model.buffers[0].data.data() + view.byteOffset;
  EXPECT_EQ(std::vector<unsigned char>(begin, begin + view.byteLength), image.image);
}

TEST(GltfWriter, MeshoptCompressedSourceIsRefused) {
  GltfSource source = sourceWithImage(tinygltf::Image{});
  source.model.images.clear();
  source.model.extensionsUsed = {"EXT_meshopt_compression"};
  Result<std::vector<unsigned char>> bytes = encodeGltf({oneBoneClip()}, &source, {});
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error().where, "extensionsUsed");
  EXPECT_NE(bytes.error().what.find("meshopt"), std::string::npos);
}

TEST(GltfWriter, ImageWithoutBytesOrUriIsAnError) {
  tinygltf::Image image;
  image.mimeType = "image/jpeg";
  const GltfSource source = sourceWithImage(image);
  Result<std::vector<unsigned char>> bytes = encodeGltf({oneBoneClip()}, &source, {});
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error().where, "images[0]");
}

// Animating a skinned mesh's own node has no effect (the validator warns about it), so a clip
// that moves one (a mapping that took a mesh node for a bone) gets no channel for it.
TEST(GltfWriter, SkinnedMeshNodeIsNeverAnimated) {
  GltfSource source;
  source.model.nodes.resize(2);
  source.model.nodes[0].name = "hand";
  source.model.nodes[1].name = "handMesh";
  source.model.nodes[1].skin = 0;
  source.model.skins.resize(1);
  source.model.skins[0].joints = {0};
  source.model.scenes.resize(1);
  source.model.scenes[0].nodes = {0, 1};
  source.joint_node = {0, 1};
  source.node_joint = {0, 1};
  Clip clip;
  clip.name = "wave";
  clip.skeleton.add("hand", -1, Transform{});
  clip.skeleton.add("handMesh", -1, Transform{});
  clip.resizeFrames(2);
  clip.local(1, 0).rotation = glm::angleAxis(0.5F, glm::vec3(0, 0, 1));
  clip.local(1, 1).rotation = glm::angleAxis(0.5F, glm::vec3(0, 0, 1));
  Result<std::vector<unsigned char>> bytes = encodeGltf({clip}, &source, {});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  const tinygltf::Model model = parse(bytes.value());
  ASSERT_EQ(model.animations[0].channels.size(), 1U);
  EXPECT_EQ(model.animations[0].channels[0].target_node, 0);
}

class TemporaryFolder : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("emotionize-writer-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

using GltfWriteFile = TemporaryFolder;

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(GltfWriteFile, WritesAndReplacesAtomicallyLeavingNoTemporaryFile) {
  const fs::path out = folder_ / "walk.gltf";
  std::ofstream(out) << "old";
  ASSERT_TRUE(
      writeGltf(out, {threeJointClip()}, nullptr, {GltfContainer::gltf, true, {}, {}}).ok());
  EXPECT_EQ(contents(out).front(), '{');
  EXPECT_EQ(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()), 1);
}

TEST_F(GltfWriteFile, MissingFolderIsAnErrorNamingIt) {
  const std::vector<unsigned char> bytes = {1, 2, 3};
  const Status status = writeFileAtomically(folder_ / "missing" / "x.glb", bytes);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().where, (folder_ / "missing").string());
  EXPECT_NE(status.error().what.find("No such file or directory"), std::string::npos);
}

TEST_F(GltfWriteFile, AtomicWriteKeepsTheBytes) {
  const std::vector<unsigned char> bytes = {'a', 0, 'b'};
  ASSERT_TRUE(writeFileAtomically(folder_ / "x.bin", bytes).ok());
  EXPECT_EQ(contents(folder_ / "x.bin"), std::string("a\0b", 3));
}

} // namespace
} // namespace emotionize
