#include "api/clip_data.hpp"

#include <optional>
#include <string>
#include <utility>

namespace emotionize::api {
namespace {

api::Transform toPlain(const emotionize::Transform& t) {
  return {{t.translation.x, t.translation.y, t.translation.z},
          {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w},
          {t.scale.x, t.scale.y, t.scale.z}};
}

emotionize::Transform fromPlain(const api::Transform& t) {
  emotionize::Transform out;
  out.translation = {t.translation[0], t.translation[1], t.translation[2]};
  out.rotation = glm::quat(t.rotation[3], t.rotation[0], t.rotation[1], t.rotation[2]);
  out.scale = {t.scale[0], t.scale[1], t.scale[2]};
  return out;
}

} // namespace

ClipData toClipData(const Clip& clip) {
  ClipData data;
  data.name = clip.name;
  data.fps = clip.fps;
  data.start_time_s = clip.start_time_s;
  for (int j = 0; j < clip.jointCount(); ++j) {
    data.joints.push_back(
        {clip.skeleton.names[j], clip.skeleton.parents[j], toPlain(clip.skeleton.rest[j])});
  }
  data.frames.reserve(clip.frames.size());
  for (const emotionize::Transform& local : clip.frames) {
    data.frames.push_back(toPlain(local));
  }
  return data;
}

Result<Clip> fromClipData(ClipData data, const std::string& where) {
  if (data.joints.empty()) {
    return Error{where, "the clip has no joints"};
  }
  if (data.frames.size() % data.joints.size() != 0) {
    return Error{where, std::to_string(data.frames.size()) + " transforms are not a whole " +
                            "number of frames of " + std::to_string(data.joints.size()) +
                            " joints"};
  }
  Clip clip;
  clip.name = std::move(data.name);
  clip.fps = data.fps;
  clip.start_time_s = data.start_time_s;
  for (std::size_t j = 0; j < data.joints.size(); ++j) {
    const Joint& joint = data.joints[j];
    if (joint.parent < -1 || joint.parent >= static_cast<int>(j)) {
      return Error{where, "joint " + std::to_string(j) + " (" + joint.name + "): parent " +
                              std::to_string(joint.parent) +
                              " does not come before it (joints are listed parents first)"};
    }
    clip.skeleton.add(joint.name, joint.parent, fromPlain(joint.rest));
  }
  clip.frames.reserve(data.frames.size());
  for (const api::Transform& local : data.frames) {
    clip.frames.push_back(fromPlain(local));
  }
  if (std::optional<std::string> broken = clip.skeleton.validate()) {
    return Error{where, *broken};
  }
  clip.makeHemisphereContinuous();
  if (std::optional<std::string> broken = clip.validate()) {
    return Error{where, *broken};
  }
  return clip;
}

} // namespace emotionize::api
