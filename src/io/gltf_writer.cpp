#include "io/gltf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <ostream>
#include <streambuf>
#include <string>

#include "build_config.hpp"

#include "core/pose.hpp"
#include "io/atomic_file.hpp"
#include "io/body_mesh.hpp"
#include "io/gltf_document.hpp"
#include "io/gltf_source.hpp"
#include "io/gltf_source_rewrite.hpp"

namespace emotionize {
namespace {

namespace tg = tinygltf;

constexpr float kPruneTolerance = 1e-6F;

bool nearlyEqual(const glm::vec3& a, const glm::vec3& b) {
  return std::abs(a.x - b.x) <= kPruneTolerance && std::abs(a.y - b.y) <= kPruneTolerance &&
         std::abs(a.z - b.z) <= kPruneTolerance;
}

bool nearlyEqual(const glm::quat& a, const glm::quat& b) {
  const glm::quat c = alignHemisphere(a, b); // q and -q are the same rotation
  return std::abs(c.w - b.w) <= kPruneTolerance && std::abs(c.x - b.x) <= kPruneTolerance &&
         std::abs(c.y - b.y) <= kPruneTolerance && std::abs(c.z - b.z) <= kPruneTolerance;
}

enum class TrackPath { translation, rotation, scale };
constexpr TrackPath kPaths[] = {TrackPath::translation, TrackPath::rotation, TrackPath::scale};

const char* pathName(TrackPath path) {
  switch (path) {
  case TrackPath::translation: return "translation";
  case TrackPath::rotation: return "rotation";
  case TrackPath::scale: return "scale";
  }
  return "";
}

template <class Value> bool sameBits(const Value& a, const Value& b) {
  return std::memcmp(&a, &b, sizeof(Value)) == 0;
}

template <class Value> bool allFinite(const Value& v) {
  for (int c = 0; c < Value::length(); ++c) {
    if (!std::isfinite(v[c])) {
      return false;
    }
  }
  return true;
}

// Whether the joint's `part` (translation, rotation or scale) leaves `rest` at some frame.
template <class Value>
bool leavesRest(const Clip& clip, int joint, Value Transform::*part, const Value& rest) {
  // A value with the rest's very bits is near it, unless the rest is not finite (inf - inf is
  // NaN, which is never near): a cheap first test that settles the common frames, where a part
  // keeps its rest value exactly (BVH offsets, unit scales).
  const bool bitsTell = allFinite(rest);
  const auto frames = static_cast<size_t>(clip.frameCount());
  const auto joints = static_cast<size_t>(clip.jointCount());
  const Transform* track = clip.frames.data() + joint; // frame k's is track[k * joints]
  for (size_t k = 0; k < frames; ++k) {
    const Value& value = track[k * joints].*part;
    if (!(bitsTell && sameBits(value, rest)) && !nearlyEqual(value, rest)) {
      return true;
    }
  }
  return false;
}

// The track's values as a new accessor, written straight into the buffer.
int addTrack(GltfBuffer& buffer, const Clip& clip, int joint, TrackPath path) {
  const auto frames = static_cast<size_t>(clip.frameCount());
  const auto joints = static_cast<size_t>(clip.jointCount());
  const Transform* track = clip.frames.data() + joint; // frame k's is track[k * joints]
  const auto local = [&](size_t k) -> const Transform& { return track[k * joints]; };
  if (path == TrackPath::rotation) {
    return buffer.addFloats(
        frames, [&](size_t k) { return quatToXyzw(glm::normalize(local(k).rotation)); });
  }
  return buffer.addFloats(frames, [&](size_t k) {
    const glm::vec3& v = path == TrackPath::translation ? local(k).translation : local(k).scale;
    return std::array<float, 3>{v.x, v.y, v.z};
  });
}

struct Track {
  int joint;
  TrackPath path;
};

// The tracks of the clip that leave their node's own transform, in joint and kPaths order.
// Joint j drives node jointNode[j]; `animation` is the one the tracks will join.
std::vector<Track> movingTracks(const tg::Model& model, const Clip& clip,
                                const std::vector<int>& jointNode, const tg::Animation& animation) {
  std::vector<Track> tracks;
  for (int joint = 0; joint < clip.jointCount(); ++joint) {
    const tg::Node& node = model.nodes[jointNode[joint]];
    if (node.skin >= 0 && node.children.empty()) {
      continue; // a skinned mesh ignores its node's transform, and nothing hangs below it
    }
    const Transform rest = nodeTransform(node);
    const bool leaves[] = {
        leavesRest(clip, joint, &Transform::translation, rest.translation),
        leavesRest(clip, joint, &Transform::rotation, rest.rotation),
        leavesRest(clip, joint, &Transform::scale, rest.scale),
    };
    for (size_t p = 0; p < std::size(kPaths); ++p) {
      if (leaves[p]) {
        tracks.push_back({joint, kPaths[p]});
      }
    }
  }
  if (tracks.empty() && animation.channels.empty()) {
    tracks.push_back({0, TrackPath::rotation}); // glTF requires at least one channel
  }
  return tracks;
}

// Appends the tracks as channels of `animation` (which may already hold channels, such as kept
// morph-weights channels), with one time accessor shared by their samplers.
void addChannels(tg::Model& model, GltfBuffer& buffer, const Clip& clip,
                 const std::vector<Track>& tracks, const std::vector<int>& jointNode,
                 tg::Animation& animation) {
  if (tracks.empty()) {
    return;
  }
  const auto frames = static_cast<size_t>(clip.frameCount());
  size_t floats = frames; // the times, then every track
  for (const Track& track : tracks) {
    floats += frames * (track.path == TrackPath::rotation ? 4 : 3);
  }
  buffer.reserve(floats * sizeof(float));
  std::vector<float> times(frames);
  for (size_t k = 0; k < frames; ++k) {
    times[k] = static_cast<float>(clip.timeOf(static_cast<int>(k)));
  }
  const int timeAccessor = buffer.addFloats(times, TINYGLTF_TYPE_SCALAR, GltfBuffer::withMinMax);

  for (const Track& track : tracks) {
    const int node = jointNode[track.joint];
    if (!model.nodes[node].matrix.empty()) {
      setNodeTransform(model.nodes[node], nodeTransform(model.nodes[node]));
    }
    tg::AnimationSampler sampler;
    sampler.input = timeAccessor;
    sampler.output = addTrack(buffer, clip, track.joint, track.path);
    sampler.interpolation = "LINEAR";
    tg::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size());
    channel.target_node = node;
    channel.target_path = pathName(track.path);
    animation.samplers.push_back(std::move(sampler));
    animation.channels.push_back(std::move(channel));
  }
}

std::vector<float> flatten(const std::vector<glm::vec3>& vectors) {
  std::vector<float> values;
  values.reserve(vectors.size() * 3);
  for (const glm::vec3& v : vectors) {
    values.insert(values.end(), {v.x, v.y, v.z});
  }
  return values;
}

Status checkClip(const Clip& clip, int index) {
  const std::string where = "clip " + std::to_string(index) + " '" + clip.name + "'";
  if (clip.frameCount() == 0) {
    return Error{where, "has no frames; a glTF animation needs at least one key"};
  }
  if (auto problem = clip.validate()) {
    return Error{where, *problem};
  }
  return {};
}

Status checkClips(const std::vector<Clip>& clips, const GltfSource* source) {
  if (clips.empty()) {
    return Error{"", "no clips to write"};
  }
  for (size_t i = 0; i < clips.size(); ++i) {
    if (Status status = checkClip(clips[i], static_cast<int>(i)); !status.ok()) {
      return status;
    }
    const Clip& clip = clips[i];
    const std::string where = "clip " + std::to_string(i) + " '" + clip.name + "'";
    if (source != nullptr) {
      if (static_cast<size_t>(clip.jointCount()) != source->joint_node.size()) {
        return Error{where, "has " + std::to_string(clip.jointCount()) +
                                " joints, expected one per node of the source document (" +
                                std::to_string(source->joint_node.size()) + ")"};
      }
      const auto nodes = static_cast<int>(source->model.nodes.size());
      for (const int node : source->joint_node) {
        if (node < 0 || node >= nodes) {
          return Error{where, "maps a joint to node " + std::to_string(node) +
                                  ", which the source document does not have"};
        }
      }
    } else if (clip.skeleton.names != clips[0].skeleton.names ||
               clip.skeleton.parents != clips[0].skeleton.parents) {
      return Error{where, "has a different skeleton than clip 0; clips written to one document "
                          "must share their joints"};
    }
  }
  return {};
}

// The part of `body` whose vertices `keep` selects, with indices renumbered and joints mapped
// through `skinIndex` (skeleton joint -> index in the skin).
BodyMesh bodyPart(const BodyMesh& body, const std::vector<bool>& keep,
                  const std::vector<int>& skinIndex) {
  BodyMesh part;
  std::vector<std::uint32_t> newIndex(body.positions.size(), 0);
  for (size_t v = 0; v < body.positions.size(); ++v) {
    if (keep[body.joints[v]]) {
      newIndex[v] = static_cast<std::uint32_t>(part.positions.size());
      part.positions.push_back(body.positions[v]);
      part.normals.push_back(body.normals[v]);
      part.joints.push_back(static_cast<std::uint16_t>(skinIndex[body.joints[v]]));
    }
  }
  for (const std::uint32_t index : body.indices) {
    if (keep[body.joints[index]]) { // a capsule's vertices all belong to one joint
      part.indices.push_back(newIndex[index]);
    }
  }
  return part;
}

void addBodyMesh(tg::Model& model, GltfBuffer& buffer, const BodyMesh& body, int skin,
                 const std::string& name) {
  if (body.indices.empty()) {
    return;
  }
  const auto skinJoints = static_cast<int>(model.skins[skin].joints.size());
  tg::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  if (model.materials.empty()) {
    tg::Material material;
    material.name = "body";
    material.pbrMetallicRoughness.baseColorFactor = {0.72, 0.74, 0.78, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    model.materials.push_back(std::move(material));
  }
  primitive.material = 0;
  primitive.attributes["POSITION"] =
      buffer.addFloats(flatten(body.positions), TINYGLTF_TYPE_VEC3, GltfBuffer::withMinMax,
                       TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["NORMAL"] =
      buffer.addFloats(flatten(body.normals), TINYGLTF_TYPE_VEC3, GltfBuffer::withoutMinMax,
                       TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["JOINTS_0"] = buffer.addJoints(body.joints, skinJoints);
  std::vector<float> weights(body.positions.size() * 4, 0.0F);
  for (size_t v = 0; v < body.positions.size(); ++v) {
    weights[v * 4] = 1.0F; // rigid: the whole weight on the bone's joint
  }
  primitive.attributes["WEIGHTS_0"] = buffer.addFloats(
      weights, TINYGLTF_TYPE_VEC4, GltfBuffer::withoutMinMax, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices = buffer.addIndices(body.indices);

  tg::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(mesh));

  // The skinned node sits at the scene root without a transform: skinning ignores both.
  tg::Node node;
  node.name = name;
  node.mesh = static_cast<int>(model.meshes.size()) - 1;
  node.skin = skin;
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()));
  model.nodes.push_back(std::move(node));
}

// One skin per root of the skeleton (a skin's joints must share a root) over that root's
// joints, and unless !options.body_mesh the part of the body those joints carry. tracks[i] are clip
// i's moving tracks.
void addSkinsAndBody(tg::Model& model, GltfBuffer& buffer, const std::vector<Clip>& clips,
                     const std::vector<std::vector<Track>>& tracks,
                     const GltfWriteOptions& options) {
  const Skeleton& skeleton = clips[0].skeleton;
  std::vector<Transform> modelRest;
  localToModel(skeleton, skeleton.rest, modelRest);
  // A joint without a translation track stays within 1e-6 per component of its node's
  // translation, which is the skeleton's rest translation, in every frame of every clip: well
  // within the body's 1 cm, so its offset need not be tested again.
  std::vector<bool> keptOffsets(skeleton.size(), true);
  for (const std::vector<Track>& clipTracks : tracks) {
    for (const Track& track : clipTracks) {
      if (track.path == TrackPath::translation) {
        keptOffsets[track.joint] = false;
      }
    }
  }
  const BodyMesh body = options.body_mesh && skeleton.size() <= 65536
                            ? buildBodyMesh(skeleton, clips, options.body, keptOffsets)
                            : BodyMesh{};
  const int roots =
      static_cast<int>(std::count(skeleton.parents.begin(), skeleton.parents.end(), -1));
  std::vector<int> rootOf(skeleton.size(), -1);
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    const int parent = skeleton.parents[joint];
    rootOf[joint] = parent < 0 ? joint : rootOf[parent];
  }
  for (int root = 0; root < skeleton.size(); ++root) {
    if (skeleton.parents[root] >= 0) {
      continue;
    }
    tg::Skin skin;
    skin.name = roots == 1 ? "skeleton" : skeleton.names[root];
    skin.skeleton = root;
    std::vector<bool> inSkin(skeleton.size(), false);
    std::vector<int> skinIndex(skeleton.size(), -1);
    std::vector<float> inverseBind;
    for (int joint = root; joint < skeleton.size(); ++joint) {
      if (rootOf[joint] != root) {
        continue;
      }
      inSkin[joint] = true;
      skinIndex[joint] = static_cast<int>(skin.joints.size());
      skin.joints.push_back(joint);
      glm::mat4 m = glm::inverse(modelRest[joint].matrix());
      m[0][3] = m[1][3] = m[2][3] = 0.0F; // exactly affine, as the validator demands
      m[3][3] = 1.0F;
      const float* p = &m[0][0];
      inverseBind.insert(inverseBind.end(), p, p + 16);
    }
    skin.inverseBindMatrices =
        buffer.addFloats(inverseBind, TINYGLTF_TYPE_MAT4, GltfBuffer::withoutMinMax);
    model.skins.push_back(std::move(skin));
    addBodyMesh(model, buffer, bodyPart(body, inSkin, skinIndex),
                static_cast<int>(model.skins.size()) - 1,
                roots == 1 ? "body" : "body " + skeleton.names[root]);
  }
}

// The nodes of a document for clips without a source: a node per joint, in one scene.
void addSkeletonNodes(tg::Model& model, const Skeleton& skeleton) {
  model.scenes.emplace_back();
  model.defaultScene = 0;
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    tg::Node node;
    node.name = skeleton.names[joint];
    setNodeTransform(node, skeleton.rest[joint]);
    model.nodes.push_back(std::move(node));
    const int parent = skeleton.parents[joint];
    if (parent < 0) {
      model.scenes[0].nodes.push_back(joint);
    } else {
      model.nodes[parent].children.push_back(joint);
    }
  }
}

// An output stream buffer that appends to a byte vector, so tinygltf writes the file's bytes
// straight into the vector encodeGltf returns.
class ByteSink : public std::streambuf {
public:
  explicit ByteSink(std::vector<unsigned char>& bytes) : bytes_(bytes) {}

protected:
  std::streamsize xsputn(const char* text, std::streamsize count) override {
    const auto* first = reinterpret_cast<const unsigned char*>(text);
    bytes_.insert(bytes_.end(), first, first + count);
    return count;
  }
  int_type overflow(int_type c) override {
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      bytes_.push_back(static_cast<unsigned char>(traits_type::to_char_type(c)));
    }
    return traits_type::not_eof(c);
  }

private:
  std::vector<unsigned char>& bytes_;
};

// Room for the whole file, so that it is not moved while it grows: the buffers (as base64 text
// in a .gltf) and an allowance for the JSON text. A larger file just grows the vector again.
size_t expectedFileSize(const tg::Model& model, bool binary) {
  size_t data = 0;
  for (const tg::Buffer& buffer : model.buffers) {
    data += binary ? buffer.data.size() : (buffer.data.size() + 2) / 3 * 4;
  }
  const size_t objects = model.accessors.size() + model.bufferViews.size() + model.nodes.size() +
                         model.meshes.size() + model.materials.size() + model.images.size() +
                         model.textures.size() + model.skins.size();
  size_t channels = 0;
  for (const tg::Animation& animation : model.animations) {
    channels += animation.channels.size() + animation.samplers.size();
  }
  return data + 4096 + 256 * (objects + channels);
}

Result<std::vector<unsigned char>> serialize(tg::Model& model, GltfContainer container) {
  model.asset.version = "2.0";
  model.asset.generator = std::string("emotionize ") + build::kVersion;
  tg::TinyGLTF gltf;
  // Images are never decoded: a null writer makes tinygltf keep each image's uri or bufferView.
  gltf.SetImageWriter(nullptr, nullptr);
  const bool binary = container == GltfContainer::glb;
  std::vector<unsigned char> bytes;
  bytes.reserve(expectedFileSize(model, binary));
  ByteSink sink(bytes);
  std::ostream stream(&sink);
  try {
    if (!gltf.WriteGltfSceneToStream(&model, stream, !binary, binary)) {
      return Error{"", "tinygltf could not serialize the document"};
    }
  } catch (const std::exception& e) { // nlohmann::json refuses names that are not UTF-8
    return Error{"",
                 std::string("cannot serialize the document (names must be UTF-8): ") + e.what()};
  }
  return bytes;
}

} // namespace

Result<std::vector<unsigned char>> encodeGltf(const std::vector<Clip>& clips,
                                              const GltfSource* source,
                                              const GltfWriteOptions& options) {
  if (Status status = checkClips(clips, source); !status.ok()) {
    return status.error();
  }
  tg::Model model;
  GltfBuffer buffer(model);
  std::vector<tg::Animation> animations;
  std::vector<int> jointNode;
  std::vector<std::vector<Track>> tracks(clips.size());
  if (source != nullptr) {
    Result<std::vector<tg::Animation>> kept = rewriteSourceDocument(*source, clips, buffer);
    if (!kept.ok()) {
      return kept.error();
    }
    animations = std::move(kept.value());
    jointNode = source->joint_node;
  } else {
    // Tracks first: the body mesh uses them. Skeleton nodes have no matrix, so writing a clip's
    // channels changes no node the next clip's tracks are measured against.
    addSkeletonNodes(model, clips[0].skeleton);
    animations.resize(clips.size());
    for (int joint = 0; joint < clips[0].jointCount(); ++joint) {
      jointNode.push_back(joint);
    }
    for (size_t i = 0; i < clips.size(); ++i) {
      tracks[i] = movingTracks(model, clips[i], jointNode, animations[i]);
    }
    addSkinsAndBody(model, buffer, clips, tracks, options);
  }
  if (!options.animation_names.empty() && options.animation_names.size() != clips.size()) {
    return Error{"", std::to_string(options.animation_names.size()) + " animation names for " +
                         std::to_string(clips.size()) + " clips"};
  }
  for (size_t i = 0; i < clips.size(); ++i) {
    animations[i].name =
        options.animation_names.empty() ? clips[i].name : options.animation_names[i];
    if (source != nullptr) { // after the previous clip's channels rewrote matrix nodes as TRS
      tracks[i] = movingTracks(model, clips[i], jointNode, animations[i]);
    }
    addChannels(model, buffer, clips[i], tracks[i], jointNode, animations[i]);
  }
  model.animations = std::move(animations);
  buffer.finish();
  return serialize(model, options.container);
}

Status writeGltf(const std::filesystem::path& out, const std::vector<Clip>& clips,
                 const GltfSource* source, const GltfWriteOptions& options) {
  Result<std::vector<unsigned char>> bytes = encodeGltf(clips, source, options);
  if (!bytes.ok()) {
    Error error = bytes.error();
    error.where = error.where.empty() ? out.string() : out.string() + ": " + error.where;
    return error;
  }
  return writeFileAtomically(out, bytes.value());
}

} // namespace emotionize
