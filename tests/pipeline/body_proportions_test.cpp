// The procedural body of every shared BVH: every mapped joint carries skin weight in the written
// mesh (the Bandai Namco rigs' head, hands and toes end in zero-length End Sites and get tips),
// and no capsule is shorter than kMinCapsuleFraction of the body height.

#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include "io/bvh_reader.hpp"
#include "io/gltf_writer.hpp"
#include "mapping/joint_mapper.hpp"
#include "pipeline/body_proportions.hpp"
#include "pipeline/upright.hpp"
#include "support/conversion.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace tg = tinygltf;

// The skin joints (as node indices) that some vertex of the document's meshes gives weight.
std::set<int> weightedNodes(const tg::Model& model) {
  std::set<int> nodes;
  for (const tg::Node& node : model.nodes) {
    if (node.mesh < 0 || node.skin < 0) {
      continue;
    }
    const tg::Skin& skin = model.skins[node.skin];
    for (const tg::Primitive& primitive : model.meshes[node.mesh].primitives) {
      const tg::Accessor& joints = model.accessors[primitive.attributes.at("JOINTS_0")];
      const tg::Accessor& weights = model.accessors[primitive.attributes.at("WEIGHTS_0")];
      const auto bytesOf = [&](const tg::Accessor& accessor) {
        const tg::BufferView& view = model.bufferViews[accessor.bufferView];
        return model.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset;
      };
      const unsigned char* jointBytes = bytesOf(joints);
      const auto* weightValues = reinterpret_cast<const float*>(bytesOf(weights));
      const bool shorts = joints.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
      for (size_t v = 0; v < joints.count; ++v) {
        for (int c = 0; c < 4; ++c) {
          const int index = shorts ? reinterpret_cast<const std::uint16_t*>(jointBytes)[v * 4 + c]
                                   : jointBytes[v * 4 + c];
          if (weightValues[v * 4 + c] > 0.0F) {
            nodes.insert(skin.joints[index]);
          }
        }
      }
    }
  }
  return nodes;
}

TEST(BodyProportions, EveryMappedJointOfEverySharedBvhCarriesWeightAndNoCapsuleIsTiny) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  std::vector<std::filesystem::path> files = test::filesUnder(test::sharedData("bvh"), {".bvh"});
  for (const auto& file : test::filesUnder(test::sharedData("bandai-namco"), {".bvh"})) {
    files.push_back(file);
  }
  ASSERT_GT(files.size(), 100U);
  for (const std::filesystem::path& path : files) {
    Result<MotionFile> file = readBvh(path, {});
    ASSERT_TRUE(file) << file.error().message();
    (void)turnUpright(*file, UpAxis::detect, {});
    const Clip& clip = file->clips.front();
    const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
    ASSERT_TRUE(mapping) << path << ": " << mapping.error().message();
    GltfWriteOptions options;
    options.body = bodyProportions(clip.skeleton, *mapping);

    const BodyMesh body = buildBodyMesh(clip.skeleton, std::span(&clip, 1), options.body);
    const float shortest = kMinCapsuleFraction * mapping->frame.height_m;
    for (size_t capsule = 0; capsule < body.positions.size(); capsule += 14) {
      // A capsule's first two vertices are its two ends.
      const float length = glm::distance(body.positions[capsule], body.positions[capsule + 1]);
      ASSERT_GE(length, shortest * 0.999F)
          << path << ": capsule of joint " << clip.skeleton.names[body.joints[capsule]];
    }

    const Result<std::vector<unsigned char>> glb = encodeGltf(file->clips, nullptr, options);
    ASSERT_TRUE(glb) << glb.error().message();
    tg::Model model;
    tg::TinyGLTF loader;
    std::string error;
    std::string warning;
    ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &error, &warning, glb->data(),
                                            static_cast<unsigned>(glb->size())))
        << error;
    const std::set<int> weighted = weightedNodes(model);
    for (int role = 0; role < kRoleCount; ++role) {
      const int joint = mapping->roles[role].joint;
      if (joint >= 0) { // BVH output: node j is joint j
        EXPECT_TRUE(weighted.count(joint))
            << path.filename() << ": " << clip.skeleton.names[joint] << " ("
            << roleInfo(static_cast<Role>(role)).name << ") carries no skin weight";
      }
    }
  }
}

} // namespace
} // namespace emotionize
