// Real files survive the writer: BVH -> .glb keeps every joint's world position at every
// frame, glTF -> glTF keeps every node's world transform at the input's keys and the whole
// document besides the animations.

#include <cmath>
#include <cstring>
#include <map>

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "io/gltf_source.hpp"
#include "support/conversion.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;

struct Converted {
  MotionFile input;
  MotionFile output;
};

// Reads `path`, writes it to `folder` and reads the written file back.
Converted convert(const fs::path& path, const fs::path& folder, GltfContainer container) {
  Result<MotionFile> input = test::readMotion(path);
  EXPECT_TRUE(input.ok()) << input.error().message();
  if (!input.ok()) {
    return {};
  }
  Result<fs::path> written = test::writeMotion(input.value(), folder, container);
  EXPECT_TRUE(written.ok()) << written.error().message();
  if (!written.ok()) {
    return {};
  }
  Result<MotionFile> output = readGltf(written.value());
  EXPECT_TRUE(output.ok()) << output.error().message();
  if (!output.ok()) {
    return {};
  }
  return {std::move(input.value()), std::move(output.value())};
}

// The largest distance between a joint's world position in `a` and the same-named joint's in
// `b`, over every frame; -1 (with a test failure) when the two do not line up.
double worstPositionError(const Clip& a, const Clip& b) {
  EXPECT_EQ(a.frameCount(), b.frameCount()) << a.name;
  EXPECT_NEAR(a.fps, b.fps, 1e-6 * a.fps) << a.name;
  if (a.frameCount() != b.frameCount()) {
    return -1.0;
  }
  std::vector<int> joint(a.jointCount());
  for (int j = 0; j < a.jointCount(); ++j) {
    joint[j] = b.skeleton.find(a.skeleton.names[j]);
    EXPECT_GE(joint[j], 0) << "joint '" << a.skeleton.names[j] << "' is missing in the output";
    if (joint[j] < 0) {
      return -1.0;
    }
  }
  const std::vector<glm::vec3> pa = modelPositions(a);
  const std::vector<glm::vec3> pb = modelPositions(b);
  double worst = 0.0;
  for (int k = 0; k < a.frameCount(); ++k) {
    for (int j = 0; j < a.jointCount(); ++j) {
      const glm::vec3 d = pa[static_cast<size_t>(k) * a.jointCount() + j] -
                          pb[static_cast<size_t>(k) * b.jointCount() + joint[j]];
      worst = std::max(worst, static_cast<double>(glm::length(d)));
    }
  }
  return worst;
}

void expectBvhRoundTrip(const fs::path& folder) {
  const std::vector<fs::path> files = test::filesUnder(folder, {".bvh"});
  ASSERT_FALSE(files.empty());
  const ScratchFolder scratch("roundtrip-bvh");
  for (const fs::path& file : files) {
    const Converted converted = convert(file, scratch.path(), GltfContainer::glb);
    ASSERT_EQ(converted.input.clips.size(), 1U) << file;
    ASSERT_EQ(converted.output.clips.size(), 1U) << file;
    const double worst = worstPositionError(converted.input.clips[0], converted.output.clips[0]);
    EXPECT_GE(worst, 0.0) << file;
    EXPECT_LE(worst, 1e-4) << file << ": joint world positions differ by up to " << worst << " m";
  }
}

TEST(RoundTrip, BvhFromOtherSourcesKeepsJointWorldPositions) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  expectBvhRoundTrip(test::sharedData("bvh"));
}

TEST(RoundTrip, BandaiNamcoBvhKeepsJointWorldPositions) {
  EMOTIONIZE_REQUIRE_SHARED("bandai-namco");
  expectBvhRoundTrip(test::sharedData("bandai-namco"));
}

TEST(RoundTrip, SampleBvhKeepsJointWorldPositions) {
  expectBvhRoundTrip(test::sourceDir() / "samples");
}

// How far apart two models' world transforms may be. glTF stores float32, whose rounding (about
// 6e-8 relative) the reader's re-sampling brings in once per joint of a chain; at the Fox's
// 100-unit scale (the only shared model not in metres) that alone exceeds 1e-5, so the bound
// grows with the model's size: 1e-5 m for models up to 1 m from the origin.
double translationTolerance(const Clip& clip) {
  double extent = 1.0;
  for (const Transform& t : modelPose(clip, 0)) {
    extent = std::max(extent, static_cast<double>(glm::length(t.translation)));
  }
  return 1e-5 * extent;
}

// Every node's world transform at every frame of every clip: translations within
// translationTolerance, rotation matrices and relative scales within 1e-5.
void expectSameWorldTransforms(const MotionFile& a, const MotionFile& b) {
  ASSERT_EQ(a.clips.size(), b.clips.size()) << a.path;
  for (size_t c = 0; c < a.clips.size(); ++c) {
    const Clip& ca = a.clips[c];
    const Clip& cb = b.clips[c];
    EXPECT_EQ(ca.name, cb.name);
    ASSERT_EQ(ca.skeleton.names, cb.skeleton.names) << a.path;
    ASSERT_EQ(ca.frameCount(), cb.frameCount()) << a.path << " " << ca.name;
    EXPECT_NEAR(ca.fps, cb.fps, 1e-9 * ca.fps);
    EXPECT_NEAR(ca.start_time_s, cb.start_time_s, 1e-6);
    double translation = 0.0;
    double rotation = 0.0;
    double scale = 0.0;
    for (int k = 0; k < ca.frameCount(); ++k) {
      const std::vector<Transform> ma = modelPose(ca, k);
      const std::vector<Transform> mb = modelPose(cb, k);
      for (size_t j = 0; j < ma.size(); ++j) {
        translation = std::max(
            translation, static_cast<double>(glm::length(ma[j].translation - mb[j].translation)));
        const glm::mat3 d = glm::mat3_cast(ma[j].rotation) - glm::mat3_cast(mb[j].rotation);
        for (int col = 0; col < 3; ++col) {
          rotation = std::max(rotation, static_cast<double>(glm::length(d[col])));
        }
        scale = std::max(scale, static_cast<double>(glm::length(ma[j].scale - mb[j].scale) /
                                                    glm::length(ma[j].scale)));
      }
    }
    EXPECT_LE(translation, translationTolerance(ca)) << a.path << " animation '" << ca.name << "'";
    EXPECT_LE(rotation, 1e-5) << a.path << " animation '" << ca.name << "'";
    EXPECT_LE(scale, 1e-5) << a.path << " animation '" << ca.name << "'";
  }
}

size_t weightsChannels(const tinygltf::Model& model) {
  size_t n = 0;
  for (const tinygltf::Animation& animation : model.animations) {
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      n += channel.target_path == "weights" ? 1 : 0;
    }
  }
  return n;
}

std::vector<unsigned char> imageBytes(const tinygltf::Model& model, const tinygltf::Image& image) {
  if (image.bufferView < 0) {
    return image.image; // the reader keeps data: URI images' encoded bytes here
  }
  const tinygltf::BufferView& view = model.bufferViews[image.bufferView];
  const auto* begin = model.buffers[view.buffer].data.data() + view.byteOffset;
  return {begin, begin + view.byteLength};
}

// An accessor's content, without its index (which the writer renumbers).
std::string accessorSummary(const tinygltf::Model& model, int index) {
  if (index < 0) {
    return "none";
  }
  const tinygltf::Accessor& a = model.accessors[index];
  std::string out = std::to_string(a.count) + "x" + std::to_string(a.type) + "/" +
                    std::to_string(a.componentType) + (a.normalized ? "n" : "") + " min";
  for (const double v : a.minValues) {
    out += " " + std::to_string(v);
  }
  out += " max";
  for (const double v : a.maxValues) {
    out += " " + std::to_string(v);
  }
  return out;
}

void expectSameMeshes(const tinygltf::Model& a, const tinygltf::Model& b) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    EXPECT_EQ(a.meshes[m].name, b.meshes[m].name);
    EXPECT_EQ(a.meshes[m].weights, b.meshes[m].weights);
    ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
    for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
      const tinygltf::Primitive& pa = a.meshes[m].primitives[p];
      const tinygltf::Primitive& pb = b.meshes[m].primitives[p];
      const std::string where =
          "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
      EXPECT_EQ(pa.material, pb.material) << where;
      EXPECT_EQ(pa.mode, pb.mode) << where;
      EXPECT_EQ(accessorSummary(a, pa.indices), accessorSummary(b, pb.indices)) << where;
      ASSERT_EQ(pa.attributes.size(), pb.attributes.size()) << where;
      for (const auto& [name, index] : pa.attributes) {
        ASSERT_EQ(pb.attributes.count(name), 1U) << where << " " << name;
        EXPECT_EQ(accessorSummary(a, index), accessorSummary(b, pb.attributes.at(name)))
            << where << " " << name;
      }
      ASSERT_EQ(pa.targets.size(), pb.targets.size()) << where;
      for (size_t t = 0; t < pa.targets.size(); ++t) {
        for (const auto& [name, index] : pa.targets[t]) {
          ASSERT_EQ(pb.targets[t].count(name), 1U) << where << " target " << t << " " << name;
          EXPECT_EQ(accessorSummary(a, index), accessorSummary(b, pb.targets[t].at(name)));
        }
      }
    }
  }
}

void expectSameMaterials(const tinygltf::Model& a, const tinygltf::Model& b) {
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (size_t m = 0; m < a.materials.size(); ++m) {
    const tinygltf::Material& ma = a.materials[m];
    const tinygltf::Material& mb = b.materials[m];
    EXPECT_EQ(ma.name, mb.name);
    EXPECT_TRUE(ma.pbrMetallicRoughness == mb.pbrMetallicRoughness) << "materials[" << m << "]";
    EXPECT_TRUE(ma.normalTexture == mb.normalTexture) << "materials[" << m << "]";
    EXPECT_TRUE(ma.occlusionTexture == mb.occlusionTexture) << "materials[" << m << "]";
    EXPECT_TRUE(ma.emissiveTexture == mb.emissiveTexture) << "materials[" << m << "]";
    EXPECT_EQ(ma.emissiveFactor, mb.emissiveFactor);
    EXPECT_EQ(ma.alphaMode, mb.alphaMode);
    EXPECT_EQ(ma.doubleSided, mb.doubleSided);
    EXPECT_TRUE(ma.extras == mb.extras) << "materials[" << m << "].extras";
    EXPECT_TRUE(ma.extensions == mb.extensions) << "materials[" << m << "].extensions";
  }
}

// Everything but the animations survives: nodes, meshes, skins, materials, textures, images
// (byte for byte) and the morph-target weights channels.
void expectDocumentSurvives(const GltfSource& in, const GltfSource& out) {
  const tinygltf::Model& a = in.model;
  const tinygltf::Model& b = out.model;
  expectSameMeshes(a, b);
  expectSameMaterials(a, b);
  EXPECT_TRUE(a.textures == b.textures);
  EXPECT_TRUE(a.samplers == b.samplers);
  EXPECT_EQ(a.extensionsUsed, b.extensionsUsed);
  EXPECT_EQ(weightsChannels(a), weightsChannels(b));
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t n = 0; n < a.nodes.size(); ++n) {
    EXPECT_EQ(a.nodes[n].name, b.nodes[n].name);
    EXPECT_EQ(a.nodes[n].mesh, b.nodes[n].mesh);
    EXPECT_EQ(a.nodes[n].skin, b.nodes[n].skin);
    EXPECT_EQ(a.nodes[n].children, b.nodes[n].children);
    EXPECT_EQ(a.nodes[n].weights, b.nodes[n].weights);
  }
  ASSERT_EQ(a.skins.size(), b.skins.size());
  for (size_t s = 0; s < a.skins.size(); ++s) {
    EXPECT_EQ(a.skins[s].joints, b.skins[s].joints);
    EXPECT_EQ(a.skins[s].skeleton, b.skins[s].skeleton);
    EXPECT_EQ(accessorSummary(a, a.skins[s].inverseBindMatrices),
              accessorSummary(b, b.skins[s].inverseBindMatrices));
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_FALSE(imageBytes(a, a.images[i]).empty());
    EXPECT_EQ(imageBytes(a, a.images[i]), imageBytes(b, b.images[i])) << "images[" << i << "]";
  }
}

class GltfRoundTrip : public ::testing::TestWithParam<GltfContainer> {};

void expectGltfRoundTrip(const std::vector<fs::path>& files, GltfContainer container) {
  const ScratchFolder scratch("roundtrip-gltf");
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Converted converted = convert(file, scratch.path(), container);
    ASSERT_TRUE(converted.input.gltf && converted.output.gltf);
    expectSameWorldTransforms(converted.input, converted.output);
    expectDocumentSurvives(*converted.input.gltf, *converted.output.gltf);
  }
}

// The largest key time of every sampler of every animation, by channel target path.
std::vector<std::map<std::string, float>> lastKeyByPath(const tinygltf::Model& model) {
  std::vector<std::map<std::string, float>> out;
  for (const tinygltf::Animation& animation : model.animations) {
    std::map<std::string, float>& last = out.emplace_back();
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      const tinygltf::Accessor& input = model.accessors[animation.samplers[channel.sampler].input];
      last[channel.target_path] =
          std::max(last[channel.target_path], static_cast<float>(input.maxValues.at(0)));
    }
  }
  return out;
}

// A clip played twice as fast takes the morph-target weights channels along: they end with it.
TEST(RoundTrip, WeightsChannelsFollowATimeWarpedClip) {
  EMOTIONIZE_REQUIRE_SHARED("gltf/RobotExpressive/RobotExpressive.glb");
  Result<MotionFile> input = readGltf(test::sharedData("gltf/RobotExpressive/RobotExpressive.glb"));
  ASSERT_TRUE(input.ok()) << input.error().message();
  std::vector<Clip> faster = input->clips;
  for (Clip& clip : faster) {
    clip.fps *= 2.0;
  }
  Result<std::vector<unsigned char>> bytes = encodeGltf(faster, input->gltf.get(), {});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err;
  std::string warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, bytes->data(),
                                          static_cast<unsigned>(bytes->size())))
      << err;
  const std::vector<std::map<std::string, float>> last = lastKeyByPath(model);
  ASSERT_EQ(last.size(), faster.size());
  for (size_t i = 0; i < faster.size(); ++i) {
    const float end = static_cast<float>(faster[i].timeOf(faster[i].frameCount() - 1));
    ASSERT_EQ(last[i].count("weights"), 1U) << faster[i].name;
    EXPECT_NEAR(last[i].at("weights"), end, 1e-5F) << faster[i].name;
    EXPECT_NEAR(last[i].at("rotation"), end, 1e-5F) << faster[i].name;
  }
}

TEST_P(GltfRoundTrip, KeepsNodeWorldTransformsAndTheDocument) {
  EMOTIONIZE_REQUIRE_SHARED("gltf");
  const std::vector<fs::path> files = test::filesUnder(test::sharedData("gltf"), {".gltf", ".glb"});
  ASSERT_EQ(files.size(), 6U);
  expectGltfRoundTrip(files, GetParam());
}

TEST_P(GltfRoundTrip, SampleKeepsNodeWorldTransformsAndTheDocument) {
  const std::vector<fs::path> files =
      test::filesUnder(test::sourceDir() / "samples", {".gltf", ".glb"});
  ASSERT_FALSE(files.empty());
  expectGltfRoundTrip(files, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Containers, GltfRoundTrip,
                         ::testing::Values(GltfContainer::gltf, GltfContainer::glb),
                         [](const auto& param) {
                           return param.param == GltfContainer::gltf ? "gltf" : "glb";
                         });

} // namespace
} // namespace emotionize
