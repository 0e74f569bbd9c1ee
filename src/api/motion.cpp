// include/emotionize/motion.hpp: the readers (io/motion_reader.hpp, io/bvh_reader.hpp,
// io/gltf_reader.hpp), then what processInput does before mapping (pipeline/upright.hpp,
// modify/dense_clip.hpp).

#include <emotionize/motion.hpp>

#include <spdlog/fmt/fmt.h>

#include "api/clip_data.hpp"
#include "api/handles.hpp"
#include "io/gltf_reader.hpp"
#include "io/motion_reader.hpp"
#include "modify/dense_clip.hpp"
#include "pipeline/animation_names.hpp"
#include "pipeline/upright.hpp"

namespace emotionize::api {
namespace {

namespace fs = std::filesystem;

emotionize::UpAxis internalUp(api::UpAxis up) {
  switch (up) {
  case api::UpAxis::y: return emotionize::UpAxis::y;
  case api::UpAxis::z: return emotionize::UpAxis::z;
  case api::UpAxis::detect: break;
  }
  return emotionize::UpAxis::detect;
}

// {name} of every animation (pipeline/animation_names.hpp).
std::vector<std::string> animationNames(const MotionFile& file, const std::string& name) {
  std::vector<std::string> names;
  const auto count = static_cast<int>(file.clips.size());
  for (int a = 0; a < count; ++a) {
    const std::string own =
        static_cast<std::size_t>(a) < file.clip_names.size() ? file.clip_names[a] : "";
    names.push_back(inputAnimationName(own, fs::path(name).stem().string(), a, count));
  }
  return names;
}

Result<Motion> finish(Result<MotionFile> read, const std::string& name, const LoadOptions& options,
                      bool fromClips = false) {
  if (!read) {
    return read.error();
  }
  Motion::Impl impl{std::move(read.value()), name, fromClips, std::nullopt, {}};
  MotionFile& file = impl.file;
  if (!file.up_axis_declared) {
    impl.orientation = turnUpright(file, internalUp(options.up),
                                   detail::Access::impl(options.character).file.mapping);
  }
  if (file.clips.empty()) {
    return Error{name, "the file holds no animation"};
  }
  for (Clip& clip : file.clips) {
    if (std::optional<Clip> dense = densified(clip)) {
      file.notes.push_back(fmt::format("{}: keyed at {:.4g} fps, sparser than {:.4g} fps; "
                                       "resampled at {:.4g} fps for the time warp (the output "
                                       "keeps that rate)",
                                       clip.name, clip.fps, kMinClipFps, dense->fps));
      clip = std::move(*dense);
    }
  }
  impl.animation_names = animationNames(file, name);
  return detail::Access::make<Motion>(std::move(impl));
}

ReadOptions readOptions(const LoadOptions& options) {
  ReadOptions read;
  read.bvh.scale_to_metres = options.bvh_scale;
  return read;
}

} // namespace

const std::string& Motion::name() const {
  return impl_->name;
}

std::string Motion::format() const {
  if (impl_->from_clips) {
    return "clips";
  }
  switch (impl_->file.format) {
  case MotionFormat::bvh: return "bvh";
  case MotionFormat::gltf: return "gltf";
  case MotionFormat::glb: return "glb";
  case MotionFormat::fbx: return "fbx";
  case MotionFormat::collada: return "dae";
  }
  return "";
}

std::size_t Motion::animationCount() const {
  return impl_->file.clips.size();
}

std::string Motion::animationName(std::size_t index) const {
  return impl_->animation_names.at(index);
}

ClipData Motion::clip(std::size_t index) const {
  return toClipData(impl_->file.clips.at(index));
}

const std::vector<std::string>& Motion::notes() const {
  return impl_->file.notes;
}

Result<Motion> Motion::fromClips(std::vector<ClipData> clips, const std::string& name) {
  MotionFile file;
  file.path = name;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const std::string where = name + ": clips[" + std::to_string(c) + "]";
    Result<Clip> clip = fromClipData(std::move(clips[c]), where);
    if (!clip) {
      return clip.error();
    }
    const Skeleton& first = file.clips.empty() ? clip->skeleton : file.clips.front().skeleton;
    if (clip->skeleton.names != first.names || clip->skeleton.parents != first.parents) {
      return Error{where, "its joints differ from clips[0]'s (all clips share one skeleton)"};
    }
    file.clip_names.push_back(clip->name);
    file.clips.push_back(std::move(clip.value()));
  }
  return finish(std::move(file), name, {}, true);
}

Result<Motion> loadMotionFile(const std::filesystem::path& path, const LoadOptions& options) {
  return finish(readMotionFile(path, readOptions(options)), path.string(), options);
}

Result<Motion> loadBvhText(std::string_view text, const std::string& name,
                           const LoadOptions& options) {
  return finish(parseBvh(text, name, readOptions(options).bvh), name, options);
}

Result<Motion> loadGltfBytes(std::span<const unsigned char> bytes, const std::string& name,
                             const LoadOptions& options) {
  return finish(parseGltf(bytes, name), name, options);
}

} // namespace emotionize::api
