#include "io/gltf_source_rewrite.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "io/gltf_accessor.hpp"

namespace emotionize {
namespace {

namespace tg = tinygltf;

// Key times this close count as the same (float keys of a few minutes are exact to ~1e-5 s).
constexpr double kSameTime_s = 1e-4;

// Every accessor index the document holds outside extension objects: meshes, morph targets,
// skins and the animations currently in the model.
template <class Visit> void forEachAccessorRef(tg::Model& model, Visit&& visit) {
  for (tg::Mesh& mesh : model.meshes) {
    for (tg::Primitive& primitive : mesh.primitives) {
      for (auto& attribute : primitive.attributes) {
        visit(attribute.second);
      }
      visit(primitive.indices);
      for (auto& target : primitive.targets) {
        for (auto& attribute : target) {
          visit(attribute.second);
        }
      }
    }
  }
  for (tg::Skin& skin : model.skins) {
    visit(skin.inverseBindMatrices);
  }
  for (tg::Animation& animation : model.animations) {
    for (tg::AnimationSampler& sampler : animation.samplers) {
      visit(sampler.input);
      visit(sampler.output);
    }
  }
}

// Every buffer view index outside extension objects: accessors (sparse parts too) and images.
template <class Visit> void forEachBufferViewRef(tg::Model& model, Visit&& visit) {
  for (tg::Accessor& accessor : model.accessors) {
    visit(accessor.bufferView);
    if (accessor.sparse.isSparse) {
      visit(accessor.sparse.indices.bufferView);
      visit(accessor.sparse.values.bufferView);
    }
  }
  for (tg::Image& image : model.images) {
    visit(image.bufferView);
  }
}

// Marks which indices in [0, count) are referenced; out-of-range and -1 references are ignored.
template <class ForEach>
std::vector<bool> referenced(tg::Model& model, size_t count, ForEach each) {
  std::vector<bool> used(count, false);
  each(model, [&](int& index) {
    if (index >= 0 && static_cast<size_t>(index) < count) {
      used[index] = true;
    }
  });
  return used;
}

// Keeps the elements marked in `keep` and renumbers the references to them.
template <class T, class ForEach>
void compact(tg::Model& model, std::vector<T>& items, const std::vector<bool>& keep, ForEach each) {
  std::vector<int> newIndex(items.size(), -1);
  std::vector<T> kept;
  for (size_t i = 0; i < items.size(); ++i) {
    if (keep[i]) {
      newIndex[i] = static_cast<int>(kept.size());
      kept.push_back(std::move(items[i]));
    }
  }
  items = std::move(kept);
  each(model, [&](int& index) {
    if (index >= 0 && static_cast<size_t>(index) < newIndex.size()) {
      index = newIndex[index];
    }
  });
}

const auto accessorRefs = [](tg::Model& model, auto&& visit) { forEachAccessorRef(model, visit); };
const auto bufferViewRefs = [](tg::Model& model, auto&& visit) {
  forEachBufferViewRef(model, visit);
};

template <size_t N>
bool usesAny(const tg::Model& model, const std::array<const char*, N>& extensions) {
  return std::any_of(
      model.extensionsUsed.begin(), model.extensionsUsed.end(), [&](const std::string& used) {
        return std::find(extensions.begin(), extensions.end(), used) != extensions.end();
      });
}

// Extensions whose objects hold accessor or buffer view indices, which renumbering would break.
bool holdsIndicesInExtensions(const tg::Model& model) {
  return usesAny(model, std::array{"KHR_draco_mesh_compression", "EXT_mesh_gpu_instancing"});
}

// Extensions whose data lives in buffers that no buffer view covers, which packing would lose.
bool holdsDataOutsideViews(const tg::Model& model) {
  return usesAny(model, std::array{"EXT_meshopt_compression", "KHR_meshopt_compression"});
}

// The source animation clip `name` came from: by name, else by the reader's "animation<k>"; the
// first not yet taken, else (several clips made from one animation, as --combine writes) the
// first.
int matchingAnimation(const std::vector<tg::Animation>& animations, const std::string& name,
                      const std::vector<bool>& taken) {
  int first = -1;
  for (size_t k = 0; k < animations.size(); ++k) {
    const std::string& own = animations[k].name;
    if (own == name || (own.empty() && name == "animation" + std::to_string(k))) {
      if (!taken[k]) {
        return static_cast<int>(k);
      }
      first = first < 0 ? static_cast<int>(k) : first;
    }
  }
  return first;
}

void keepWeightsChannels(const tg::Animation& from, tg::Animation& to) {
  std::map<int, int> samplerIndex;
  for (const tg::AnimationChannel& channel : from.channels) {
    if (channel.target_path != "weights" || channel.sampler < 0 ||
        static_cast<size_t>(channel.sampler) >= from.samplers.size()) {
      continue;
    }
    auto [it, added] =
        samplerIndex.try_emplace(channel.sampler, static_cast<int>(to.samplers.size()));
    if (added) {
      to.samplers.push_back(from.samplers[channel.sampler]);
    }
    tg::AnimationChannel kept = channel;
    kept.sampler = it->second;
    to.channels.push_back(std::move(kept));
  }
}

// The earliest and latest key over all samplers of a source animation: the span its clip has.
Result<std::pair<double, double>> keySpan(const tg::Model& model, const tg::Animation& animation,
                                          const std::string& where) {
  double first = std::numeric_limits<double>::infinity();
  double last = -first;
  for (size_t s = 0; s < animation.samplers.size(); ++s) {
    Result<AccessorFloats> times = readAccessorFloats(
        model, animation.samplers[s].input, where + ".samplers[" + std::to_string(s) + "].input");
    if (!times.ok()) {
      return times.error();
    }
    for (const float t : times->values) {
      first = std::min(first, static_cast<double>(t));
      last = std::max(last, static_cast<double>(t));
    }
  }
  return std::pair{first, last};
}

// New key times for the kept weights samplers of `to` (indices into to.samplers) when the clip
// no longer spans its source animation's keys: stretched linearly onto the clip's span, since
// the exact time warp is not known here. Those samplers' inputs are unset (-1) until the times
// are written, so the old time accessors count as unused.
Result<std::vector<std::pair<int, std::vector<float>>>>
retimeWeights(const tg::Model& model, const tg::Animation& from, int fromIndex, const Clip& clip,
              tg::Animation& to) {
  std::vector<std::pair<int, std::vector<float>>> retimed;
  if (to.samplers.empty()) {
    return retimed;
  }
  const std::string where = "animations[" + std::to_string(fromIndex) + "]";
  Result<std::pair<double, double>> span = keySpan(model, from, where);
  if (!span.ok()) {
    return span.error();
  }
  const auto [first, last] = span.value();
  const double start = clip.start_time_s;
  const double end = clip.start_time_s + clip.duration();
  if (std::abs(first - start) <= kSameTime_s && std::abs(last - end) <= kSameTime_s) {
    return retimed;
  }
  const double stretch = last > first ? (end - start) / (last - first) : 1.0;
  for (size_t s = 0; s < to.samplers.size(); ++s) {
    Result<AccessorFloats> times =
        readAccessorFloats(model, to.samplers[s].input, where + " weights input");
    if (!times.ok()) {
      return times.error();
    }
    std::vector<float> moved;
    for (const float t : times->values) {
      moved.push_back(static_cast<float>(start + (t - first) * stretch));
    }
    retimed.emplace_back(static_cast<int>(s), std::move(moved));
    to.samplers[s].input = -1;
  }
  return retimed;
}

// Drops what only the replaced animations used, so the validator sees no unused objects.
void dropReplacedAnimationData(tg::Model& model, const std::vector<tg::Animation>& replaced) {
  const std::vector<bool> usedAccessors = referenced(model, model.accessors.size(), accessorRefs);
  std::vector<bool> keepAccessor(model.accessors.size(), true);
  for (const tg::Animation& animation : replaced) {
    for (const tg::AnimationSampler& sampler : animation.samplers) {
      for (const int index : {sampler.input, sampler.output}) {
        if (index >= 0 && static_cast<size_t>(index) < keepAccessor.size() &&
            !usedAccessors[index]) {
          keepAccessor[index] = false;
        }
      }
    }
  }
  // Views of dropped accessors are candidates; they go unless something kept still uses them.
  std::vector<bool> candidateView(model.bufferViews.size(), false);
  for (size_t i = 0; i < model.accessors.size(); ++i) {
    if (keepAccessor[i]) {
      continue;
    }
    const tg::Accessor& accessor = model.accessors[i];
    for (const int view :
         {accessor.bufferView, accessor.sparse.isSparse ? accessor.sparse.indices.bufferView : -1,
          accessor.sparse.isSparse ? accessor.sparse.values.bufferView : -1}) {
      if (view >= 0 && static_cast<size_t>(view) < candidateView.size()) {
        candidateView[view] = true;
      }
    }
  }
  compact(model, model.accessors, keepAccessor, accessorRefs);

  const std::vector<bool> usedViews = referenced(model, model.bufferViews.size(), bufferViewRefs);
  std::vector<bool> keepView(model.bufferViews.size(), true);
  for (size_t v = 0; v < keepView.size(); ++v) {
    keepView[v] = !candidateView[v] || usedViews[v];
  }
  compact(model, model.bufferViews, keepView, bufferViewRefs);
}

std::string mimeTypeFromUri(const std::string& uri) {
  const std::string extension = uri.substr(uri.find_last_of('.') + 1);
  if (extension == "png") {
    return "image/png";
  }
  if (extension == "jpg" || extension == "jpeg") {
    return "image/jpeg";
  }
  if (extension == "webp") {
    return "image/webp";
  }
  if (extension == "ktx2") {
    return "image/ktx2";
  }
  return "";
}

// Copies every buffer view into the packed buffer, then the images' kept bytes.
Status packBuffers(tg::Model& model, GltfBuffer& buffer) {
  for (size_t i = 0; i < model.bufferViews.size(); ++i) {
    tg::BufferView& view = model.bufferViews[i];
    const bool inside = view.buffer >= 0 &&
                        static_cast<size_t>(view.buffer) < model.buffers.size() &&
                        view.byteOffset <= model.buffers[view.buffer].data.size() &&
                        view.byteLength <= model.buffers[view.buffer].data.size() - view.byteOffset;
    if (!inside) {
      return Error{"bufferViews[" + std::to_string(i) + "]", "lies outside its buffer"};
    }
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
    const size_t offset =
        buffer.append({data.data() + view.byteOffset, view.byteLength}, view.byteOffset);
    view.buffer = 0;
    view.byteOffset = offset;
  }
  for (size_t i = 0; i < model.images.size(); ++i) {
    tg::Image& image = model.images[i];
    if (image.bufferView >= 0) {
      continue;
    }
    const bool bytesKept = image.as_is && !image.image.empty();
    const std::string mimeType =
        image.mimeType.empty() ? mimeTypeFromUri(image.uri) : image.mimeType;
    if (bytesKept && !mimeType.empty()) {
      image.bufferView = buffer.addView(image.image);
      image.mimeType = mimeType;
      image.uri.clear();
    } else if (image.uri.empty()) {
      return Error{
          "images[" + std::to_string(i) + "]",
          "the reader kept neither the image's bytes nor its uri, so it cannot be written"};
    }
    image.image.clear();
    image.as_is = false;
  }
  return {};
}

} // namespace

Result<std::vector<tg::Animation>> rewriteSourceDocument(const GltfSource& source,
                                                         const std::vector<Clip>& clips,
                                                         GltfBuffer& buffer) {
  if (holdsDataOutsideViews(source.model)) {
    return Error{"extensionsUsed", "meshopt-compressed documents are not supported (their "
                                   "compressed buffers cannot be repacked); decompress first, "
                                   "for example with gltfpack -noq"};
  }
  tg::Model& model = buffer.model();
  model = source.model;
  const std::vector<tg::Animation> replaced = std::move(model.animations);
  model.animations.assign(clips.size(), tg::Animation{});
  std::vector<bool> taken(replaced.size(), false);
  std::vector<std::vector<std::pair<int, std::vector<float>>>> retimed(clips.size());
  for (size_t i = 0; i < clips.size(); ++i) {
    const int k = matchingAnimation(replaced, clips[i].name, taken);
    if (k < 0) {
      continue;
    }
    taken[k] = true;
    keepWeightsChannels(replaced[k], model.animations[i]);
    model.animations[i].extras = replaced[k].extras;
    model.animations[i].extensions = replaced[k].extensions;
    auto times = retimeWeights(source.model, replaced[k], k, clips[i], model.animations[i]);
    if (!times.ok()) {
      return times.error();
    }
    retimed[i] = std::move(times.value());
  }
  if (!holdsIndicesInExtensions(model)) {
    dropReplacedAnimationData(model, replaced);
  }
  if (Status status = packBuffers(model, buffer); !status.ok()) {
    return status.error();
  }
  for (size_t i = 0; i < clips.size(); ++i) {
    for (const auto& [sampler, times] : retimed[i]) {
      model.animations[i].samplers[sampler].input =
          buffer.addFloats(times, TINYGLTF_TYPE_SCALAR, GltfBuffer::withMinMax);
    }
  }
  std::vector<tg::Animation> animations = std::move(model.animations);
  model.animations.clear();
  return animations;
}

} // namespace emotionize
