#include "modify/warped_source.hpp"

#include <stdexcept>
#include <string>

#include "core/pose.hpp"

namespace emotionize {

WarpedSource::WarpedSource(const Clip& source, const TimeWarp& warp, std::span<const int> joints)
    : joints_(source.skeleton, joints), frame_count_(warp.outputFrameCount()) {
  const size_t columns = joints_.joints().size();
  local_.reserve(columns * static_cast<size_t>(frame_count_));
  model_.reserve(columns * static_cast<size_t>(frame_count_));
  std::vector<Transform> local;
  std::vector<Transform> model;
  for (const double frame : warp.source_frame) {
    sampleLocalPose(source, frame, joints_, local);
    localToModel(source.skeleton, local, joints_, model);
    for (const int j : joints_.joints()) {
      local_.push_back(local[j]);
      model_.push_back(model[j]);
    }
  }
}

size_t WarpedSource::index(int frame, int joint) const {
  const int column = joints_.column(joint);
  if (column < 0 || frame < 0 || frame >= frame_count_) {
    throw std::logic_error("the warped source holds no joint " + std::to_string(joint) +
                           " at output frame " + std::to_string(frame));
  }
  return static_cast<size_t>(frame) * joints_.joints().size() + static_cast<size_t>(column);
}

const Transform& WarpedSource::local(int frame, int joint) const {
  return local_[index(frame, joint)];
}

const Transform& WarpedSource::model(int frame, int joint) const {
  return model_[index(frame, joint)];
}

} // namespace emotionize
