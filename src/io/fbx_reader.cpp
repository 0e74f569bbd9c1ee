#include "io/fbx_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include <assimp/scene.h>

#include "io/assimp_import.hpp"
#include "io/assimp_scene.hpp"
#include "io/fbx_container.hpp"
#include "io/fbx_document.hpp"
#include "io/gltf_sampler.hpp"
#include "io/key_rate.hpp"

namespace emotionize {
namespace {

constexpr double kMaxFps = 120.0;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

Result<std::vector<unsigned char>> readBytes(const std::filesystem::path& path,
                                             const std::string& file) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) {
    return Error{file, "cannot read: " + error.message()};
  }
  if (size > kMaxFbxFileBytes) {
    return Error{file, std::to_string(size) + " bytes, more than the limit of " +
                           std::to_string(kMaxFbxFileBytes)};
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
    return Error{file, "cannot read the file"};
  }
  return bytes;
}

// One node's keys as glTF sampler tracks (times in seconds), so the glTF sampling code applies.
struct NodeTracks {
  SamplerTrack translation;
  SamplerTrack rotation;
  SamplerTrack scale;
};

template <class Key, class Store>
SamplerTrack keysToTrack(const Key* keys, unsigned count, double ticksPerSecond, int components,
                         Store store) {
  SamplerTrack track;
  track.output.components = components;
  for (unsigned k = 0; k < count; ++k) {
    const auto t = static_cast<float>(keys[k].mTime / ticksPerSecond);
    if (!track.times.empty() && !(t > track.times.back())) {
      continue; // a repeated key time: the first key wins
    }
    track.times.push_back(t);
    store(keys[k].mValue, track.output.values);
  }
  return track;
}

NodeTracks nodeTracks(const aiNodeAnim& channel, double ticksPerSecond) {
  NodeTracks out;
  const auto vec3 = [](const aiVector3D& v, std::vector<float>& values) {
    values.insert(values.end(), {v.x, v.y, v.z});
  };
  out.translation =
      keysToTrack(channel.mPositionKeys, channel.mNumPositionKeys, ticksPerSecond, 3, vec3);
  out.scale = keysToTrack(channel.mScalingKeys, channel.mNumScalingKeys, ticksPerSecond, 3, vec3);
  out.rotation = keysToTrack(channel.mRotationKeys, channel.mNumRotationKeys, ticksPerSecond, 4,
                             [](const aiQuaternion& q, std::vector<float>& values) {
                               values.insert(values.end(), {q.x, q.y, q.z, q.w});
                             });
  return out;
}

bool finiteTrack(const SamplerTrack& track) {
  return std::all_of(track.output.values.begin(), track.output.values.end(),
                     [](float v) { return std::isfinite(v); }) &&
         std::all_of(track.times.begin(), track.times.end(),
                     [](float v) { return std::isfinite(v); });
}

// The stack's own name without Assimp's "AnimStack::" prefix; "" when it has none.
std::string stackName(const aiAnimation& animation) {
  std::string name = animation.mName.C_Str();
  constexpr std::string_view kPrefix = "AnimStack::";
  if (name.rfind(kPrefix, 0) == 0) {
    name.erase(0, kPrefix.size());
  }
  return name;
}

struct AnimationClip {
  Clip clip;
  std::string own_name; // the stack's name, "" when the file gives none
  std::string note;
  bool animatesJoints = false;
};

Result<AnimationClip> readAnimation(const aiScene& scene, const AssimpJoints& joints,
                                    unsigned index, bool fbx, const std::string& file) {
  const aiAnimation& animation = *scene.mAnimations[index];
  AnimationClip out;
  Clip& clip = out.clip;
  out.own_name = stackName(animation);
  clip.name = out.own_name.empty() ? "animation" + std::to_string(index) : out.own_name;
  clip.skeleton = joints.skeleton;
  const std::string label = "animation " + std::to_string(index) + " '" + clip.name + "'";
  const double ticks = animation.mTicksPerSecond > 0.0 ? animation.mTicksPerSecond : 1.0;

  // The tracks of every chain node that has a channel.
  std::unordered_map<const aiNode*, NodeTracks> animated;
  std::vector<SamplerTrack> allTracks; // for the rate and the time span
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim& channel = *animation.mChannels[c];
    const aiNode* node = scene.mRootNode->FindNode(channel.mNodeName);
    if (node == nullptr || joints.node_joint.count(node) == 0 || animated.count(node) != 0) {
      continue;
    }
    NodeTracks tracks = nodeTracks(channel, ticks);
    for (const SamplerTrack* track : {&tracks.translation, &tracks.rotation, &tracks.scale}) {
      if (!finiteTrack(*track)) {
        return Error{file, label + ": node '" + std::string(channel.mNodeName.C_Str()) +
                               "' has a key that is not finite"};
      }
      if (!track->times.empty()) {
        allTracks.push_back(*track);
      }
    }
    animated.emplace(node, std::move(tracks));
  }
  if (allTracks.empty()) {
    out.note = label + " animates no joint; skipped";
    return out;
  }
  out.animatesJoints = true;
  double start = std::numeric_limits<double>::infinity();
  double end = -start;
  for (const SamplerTrack& track : allTracks) {
    start = std::min(start, static_cast<double>(track.times.front()));
    end = std::max(end, static_cast<double>(track.times.back()));
  }
  if (fbx && animation.mTicksPerSecond >= 1.0 && animation.mTicksPerSecond <= kMaxFps) {
    clip.fps = animation.mTicksPerSecond;
    out.note = label + ": sampled at the file's time mode, " + number(clip.fps) + " fps";
  } else {
    const KeyRate rate = chooseKeyRate(allTracks, start, label);
    clip.fps = rate.fps;
    out.note = rate.note;
  }
  const double frames = samplesToReach(start, end, clip.fps);
  const double transforms = frames * std::max(1, joints.skeleton.size());
  if (transforms > static_cast<double>(kMaxFbxTransforms)) {
    return Error{
        file, label + ": " + number(end - start) + " s at " + number(clip.fps) + " fps with " +
                  std::to_string(joints.skeleton.size()) + " joints needs " + number(transforms) +
                  " joint-frames, more than the limit of " + std::to_string(kMaxFbxTransforms)};
  }
  clip.start_time_s = start;
  clip.resizeFrames(static_cast<int>(frames));

  // Each chain node's own transform, for the parts its channel (if any) leaves out.
  std::vector<std::vector<Transform>> own(joints.chains.size());
  for (std::size_t j = 0; j < joints.chains.size(); ++j) {
    for (const aiNode* node : joints.chains[j]) {
      own[j].push_back(transformFromMatrix(toGlm(node->mTransformation)));
    }
  }
  for (int k = 0; k < clip.frameCount(); ++k) {
    const double t = clip.timeOf(k);
    for (int j = 0; j < clip.jointCount(); ++j) {
      Transform local;
      const std::vector<const aiNode*>& chain = joints.chains[j];
      for (std::size_t n = 0; n < chain.size(); ++n) {
        Transform part = own[j][n];
        if (const auto it = animated.find(chain[n]); it != animated.end()) {
          if (!it->second.translation.times.empty()) {
            part.translation = sampleVec3(it->second.translation, t);
          }
          if (!it->second.rotation.times.empty()) {
            part.rotation = sampleRotation(it->second.rotation, t);
          }
          if (!it->second.scale.times.empty()) {
            part.scale = sampleVec3(it->second.scale, t);
          }
        }
        local = local * part;
      }
      clip.local(k, j) = toOutputLocal(joints, j, local);
    }
  }
  clip.makeHemisphereContinuous();
  if (const std::optional<std::string> problem = clip.validate()) {
    return Error{file, label + ": " + *problem};
  }
  return out;
}

} // namespace

Result<MotionFile> readFbx(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string extension = lowercaseExtension(path);
  const bool fbx = extension == ".fbx";
  Result<std::vector<unsigned char>> bytes = readBytes(path, file);
  if (!bytes) {
    return bytes.error();
  }
  MotionFile out;
  out.path = path;
  out.format = fbx ? MotionFormat::fbx : MotionFormat::collada;
  if (fbx) {
    Result<FbxContainer> container = checkFbxContainer(*bytes, file);
    if (!container) {
      return container.error();
    }
    out.notes.push_back(std::string(container->binary ? "binary" : "ASCII") + " FBX version " +
                        std::to_string(container->version));
  }

  Assimp::Importer importer;
  configureAssimpImporter(importer);
  const aiScene* scene = importer.ReadFileFromMemory(bytes->data(), bytes->size(),
                                                     kAssimpImportFlags, extension.c_str() + 1);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    return Error{file, std::string("Assimp could not read the file: ") + importer.GetErrorString()};
  }
  Result<AssimpJoints> joints = assimpJoints(*scene, fbx, file);
  if (!joints) {
    return joints.error();
  }
  out.notes.push_back(joints->conversion_note);
  if (scene->mNumAnimations == 0) {
    return Error{file, "no animation: the file has no animation stack"};
  }
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    Result<AnimationClip> clip = readAnimation(*scene, *joints, a, fbx, file);
    if (!clip) {
      return clip.error();
    }
    out.notes.push_back(std::move(clip->note));
    if (clip->animatesJoints) {
      out.clip_names.push_back(clip->own_name);
      out.clips.push_back(std::move(clip->clip));
    }
  }
  if (out.clips.empty()) {
    return Error{file, "no animation: no animation stack has keys on the skeleton's joints"};
  }
  Result<FbxDocument> document = buildFbxDocument(*scene, *joints, path);
  if (!document) {
    return document.error();
  }
  out.notes.insert(out.notes.end(), document->notes.begin(), document->notes.end());
  out.gltf = std::move(document->source);
  return out;
}

} // namespace emotionize
