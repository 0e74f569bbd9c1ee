#include "io/gltf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "io/gltf_load.hpp"
#include "io/gltf_sampler.hpp"
#include "io/gltf_source.hpp"
#include "io/gltf_validate.hpp"
#include "io/key_rate.hpp"

namespace emotionize {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::vector<int> nodeParents(const tinygltf::Model& model) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    for (const int child : model.nodes[i].children) {
      parent[child] = static_cast<int>(i);
    }
  }
  return parent;
}

// Depth-first from each root in document order, children in their listed order.
std::vector<int> depthFirstOrder(const tinygltf::Model& model, const std::vector<int>& parent) {
  std::vector<int> order;
  order.reserve(model.nodes.size());
  std::vector<int> stack;
  for (std::size_t root = 0; root < model.nodes.size(); ++root) {
    if (parent[root] != -1) {
      continue;
    }
    stack.push_back(static_cast<int>(root));
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      order.push_back(node);
      const std::vector<int>& children = model.nodes[node].children;
      stack.insert(stack.end(), children.rbegin(), children.rend());
    }
  }
  return order;
}

// Node names made unique: "node<index>" for unnamed nodes, "#<index>" appended to a name that a
// lower-indexed node already has.
std::vector<std::string> uniqueNodeNames(const tinygltf::Model& model) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    std::string name =
        model.nodes[i].name.empty() ? "node" + std::to_string(i) : model.nodes[i].name;
    while (taken.count(name) != 0) {
      name += "#" + std::to_string(i);
    }
    taken.insert(name);
    names.push_back(std::move(name));
  }
  return names;
}

Transform nodeRest(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int column = 0; column < 4; ++column) {
      for (int row = 0; row < 4; ++row) {
        m[column][row] =
            static_cast<float>(node.matrix[static_cast<std::size_t>(column * 4 + row)]);
      }
    }
    return transformFromMatrix(m);
  }
  Transform rest;
  const auto f = [](double v) { return static_cast<float>(v); };
  if (node.translation.size() == 3) {
    rest.translation = {f(node.translation[0]), f(node.translation[1]), f(node.translation[2])};
  }
  if (node.rotation.size() == 4) {
    rest.rotation = glm::normalize(quatFromXyzw(
        {f(node.rotation[0]), f(node.rotation[1]), f(node.rotation[2]), f(node.rotation[3])}));
  }
  if (node.scale.size() == 3) {
    rest.scale = {f(node.scale[0]), f(node.scale[1]), f(node.scale[2])};
  }
  return rest;
}

struct AnimationClip {
  Clip clip;
  std::string note;
};

Status checkRotationKeys(const SamplerTrack& track, const std::string& file,
                         const std::string& outputPath) {
  const bool cubic = track.interpolation == Interpolation::cubicSpline;
  for (std::size_t k = 0; k < track.times.size(); ++k) {
    const float* q = track.output.element(cubic ? 3 * k + 1 : k);
    if (q[0] == 0.0F && q[1] == 0.0F && q[2] == 0.0F && q[3] == 0.0F) {
      return gltfError(file, outputPath,
                       "key " + std::to_string(k) + " is a zero quaternion, not a rotation");
    }
  }
  return {};
}

Result<AnimationClip> readAnimation(const GltfSource& source, const Skeleton& skeleton, int a,
                                    const std::string& file) {
  const tinygltf::Animation& animation = source.model.animations[a];
  const std::string path = "animations[" + std::to_string(a) + "]";
  // The samplers that channels with a target node use (weights included: their keys count for
  // the rate); trackOf maps a sampler index to its entry in `tracks`.
  std::vector<SamplerTrack> tracks;
  std::vector<int> trackOf(animation.samplers.size(), -1);
  for (const tinygltf::AnimationChannel& channel : animation.channels) {
    if (channel.target_node < 0 || trackOf[channel.sampler] != -1) {
      continue;
    }
    Result<SamplerTrack> track = loadSamplerTrack(source.model, a, channel.sampler, file);
    if (!track) {
      return track.error();
    }
    trackOf[channel.sampler] = static_cast<int>(tracks.size());
    tracks.push_back(std::move(*track));
  }
  for (const tinygltf::AnimationChannel& channel : animation.channels) {
    if (channel.target_node >= 0 && channel.target_path == "rotation") {
      const std::string output = path + ".samplers[" + std::to_string(channel.sampler) + "].output";
      if (Status s = checkRotationKeys(tracks[trackOf[channel.sampler]], file, output); !s) {
        return s.error();
      }
    }
  }
  double start = std::numeric_limits<double>::infinity();
  double end = -start;
  for (const SamplerTrack& track : tracks) {
    start = std::min(start, static_cast<double>(track.times.front()));
    end = std::max(end, static_cast<double>(track.times.back()));
  }
  if (tracks.empty()) {
    start = end = 0.0;
  }

  AnimationClip out;
  Clip& clip = out.clip;
  clip.name = animation.name.empty() ? "animation" + std::to_string(a) : animation.name;
  clip.skeleton = skeleton;
  const KeyRate rate = chooseKeyRate(tracks, start, path + " '" + clip.name + "'");
  out.note = rate.note;
  const double frames = samplesToReach(start, end, rate.fps);
  const double transforms = frames * std::max(1, skeleton.size());
  if (transforms > static_cast<double>(kMaxGltfTransforms)) {
    return gltfError(file, path,
                     number(end - start) + " s at " + number(rate.fps) + " fps with " +
                         std::to_string(skeleton.size()) + " joints needs " + number(transforms) +
                         " joint-frames, more than the limit of " +
                         std::to_string(kMaxGltfTransforms));
  }
  clip.fps = rate.fps;
  clip.start_time_s = start;
  clip.resizeFrames(static_cast<int>(frames));
  for (const tinygltf::AnimationChannel& channel : animation.channels) {
    if (channel.target_node < 0 || channel.target_path == "weights") {
      continue; // morph weights stay in the document for the writer
    }
    const int joint = source.node_joint[channel.target_node];
    const SamplerTrack& track = tracks[trackOf[channel.sampler]];
    for (int k = 0; k < clip.frameCount(); ++k) {
      Transform& local = clip.local(k, joint);
      const double t = clip.timeOf(k);
      if (channel.target_path == "translation") {
        local.translation = sampleVec3(track, t);
      } else if (channel.target_path == "scale") {
        local.scale = sampleVec3(track, t);
      } else {
        local.rotation = sampleRotation(track, t);
      }
    }
  }
  clip.makeHemisphereContinuous();
  if (const std::optional<std::string> problem = clip.validate()) {
    return gltfError(file, path, *problem);
  }
  return out;
}

} // namespace

namespace {

Result<MotionFile> motionFromDocument(Result<GltfDocument> document,
                                      const std::filesystem::path& path) {
  const std::string file = path.filename().string();
  if (!document) {
    return document.error();
  }
  if (Status valid = validateGltf(document->model, file); !valid) {
    return valid.error();
  }
  auto source = std::make_shared<GltfSource>();
  source->model = std::move(document->model);
  source->binary = document->binary;
  const tinygltf::Model& model = source->model;

  const std::vector<int> parent = nodeParents(model);
  const std::vector<std::string> names = uniqueNodeNames(model);
  source->joint_node = depthFirstOrder(model, parent);
  source->node_joint.assign(model.nodes.size(), -1);
  Skeleton skeleton;
  for (const int node : source->joint_node) {
    const int parentJoint = parent[node] == -1 ? -1 : source->node_joint[parent[node]];
    source->node_joint[node] = skeleton.add(names[node], parentJoint, nodeRest(model.nodes[node]));
  }

  MotionFile out;
  out.path = path;
  out.format = source->binary ? MotionFormat::glb : MotionFormat::gltf;
  out.notes = std::move(document->warnings);
  out.external_files = std::move(document->external_files);
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    Result<AnimationClip> clip = readAnimation(*source, skeleton, static_cast<int>(a), file);
    if (!clip) {
      return clip.error();
    }
    out.clips.push_back(std::move(clip->clip));
    out.clip_names.push_back(model.animations[a].name);
    out.notes.push_back(std::move(clip->note));
  }
  out.gltf = std::move(source);
  return out;
}

} // namespace

Result<MotionFile> readGltf(const std::filesystem::path& path) {
  return motionFromDocument(loadGltfDocument(path), path);
}

Result<MotionFile> parseGltf(std::span<const unsigned char> bytes, const std::string& name) {
  return motionFromDocument(parseGltfDocument(bytes, name), name);
}

} // namespace emotionize
