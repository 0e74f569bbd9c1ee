// include/emotionize/write.hpp over the writers (io/gltf_writer.hpp, io/bvh_writer.hpp,
// io/atomic_file.hpp) and the report (pipeline/report.hpp), with processInput's choices.

#include <emotionize/write.hpp>

#include "api/handles.hpp"
#include "io/atomic_file.hpp"
#include "io/bvh_writer.hpp"
#include "io/gltf_writer.hpp"
#include "mapping/mapping_json.hpp"
#include "pipeline/convert_plan.hpp"

namespace emotionize::api {
namespace {

emotionize::OutputFormat internalFormat(api::OutputFormat format) {
  switch (format) {
  case api::OutputFormat::gltf: return emotionize::OutputFormat::gltf;
  case api::OutputFormat::bvh: return emotionize::OutputFormat::bvh;
  case api::OutputFormat::glb: break;
  }
  return emotionize::OutputFormat::glb;
}

} // namespace

OutputFormat defaultFormat(const Motion& motion) {
  if (detail::Access::impl(motion).from_clips) {
    return OutputFormat::glb;
  }
  const emotionize::OutputFormat format = outputFormatFor(motion.name(), ConvertPlan{});
  return format == emotionize::OutputFormat::gltf ? OutputFormat::gltf : OutputFormat::glb;
}

const char* extensionOf(OutputFormat format) {
  return emotionize::extensionOf(internalFormat(format));
}

Result<std::vector<unsigned char>> encode(const Variant& variant, const EncodeOptions& options) {
  const Variant::Impl& impl = detail::Access::impl(variant);
  const PreparedMotion::Impl& prepared = detail::Access::impl(impl.prepared);
  const MotionFile& file = detail::Access::impl(prepared.motion).file;
  const OutputFormat format = options.format.value_or(defaultFormat(prepared.motion));
  if (format == OutputFormat::bvh) {
    if (impl.clips.size() != 1) {
      return Error{prepared.motion.name(), "a BVH file holds one animation, this input has " +
                                               std::to_string(impl.clips.size()) +
                                               "; write glTF (--format glb) instead"};
    }
    return encodeBvh(impl.clips.front(), file.bvh.get());
  }
  GltfWriteOptions write;
  write.container = format == OutputFormat::gltf ? GltfContainer::gltf : GltfContainer::glb;
  write.body_mesh = options.body_mesh;
  write.body = prepared.body;
  write.animation_names = impl.names;
  return encodeGltf(impl.clips, file.gltf.get(), write);
}

Status writeFileAtomically(const std::filesystem::path& path,
                           std::span<const unsigned char> bytes) {
  return emotionize::writeFileAtomically(path, bytes);
}

std::string reportJson(const PreparedMotion& prepared, std::span<const ReportedVariant> variants) {
  const PreparedMotion::Impl& impl = detail::Access::impl(prepared);
  const Motion::Impl& motion = detail::Access::impl(impl.motion);
  std::vector<ReportAnimation> sections;
  for (const PreparedAnimation& animation : impl.animations) {
    sections.push_back({&animation.prepared.clip(), &animation.prepared.segmentation(), {}});
  }
  for (const ReportedVariant& reported : variants) {
    const Variant::Impl& variant = detail::Access::impl(*reported.variant);
    for (std::size_t a = 0; a < sections.size() && a < variant.entries.size(); ++a) {
      ReportEmotion entry = variant.entries[a];
      entry.output = reported.output.filename().string();
      sections[a].emotions.push_back(std::move(entry));
    }
  }
  const PreparedClip& first = impl.animations.front().prepared;
  nlohmann::ordered_json report =
      buildReport(motion.name, mappingToJson(first.mapping(), first.clip().skeleton), sections);
  if (motion.orientation) {
    report["input"]["orientation"] = *motion.orientation;
  }
  return formatReport(report);
}

} // namespace emotionize::api
