// include/emotionize/prepare.hpp: mapping, segmentation and measurement of every animation
// (emotion/prepared_clip.hpp), as processInput prepares them, with the character file's
// settings per animation.

#include <emotionize/prepare.hpp>

#include "api/handles.hpp"
#include "pipeline/body_proportions.hpp"
#include "segment/segment_settings.hpp"

namespace emotionize::api {

const Motion& PreparedMotion::motion() const {
  return impl_->motion;
}

std::size_t PreparedMotion::animationCount() const {
  return impl_->animations.size();
}

std::size_t PreparedMotion::periodCount(std::size_t index) const {
  return impl_->animations.at(index).prepared.segmentation().periods.size();
}

const std::vector<std::string>& PreparedMotion::warnings() const {
  return impl_->warnings;
}

Result<PreparedMotion> prepare(const Motion& motion, const Character& character) {
  const CharacterFile& file = detail::Access::impl(character).file;
  PreparedMotion::Impl impl{motion, {}, {}, {}};
  for (const Clip& clip : detail::Access::impl(motion).file.clips) {
    AnimationSettings settings = settingsFor(file, clip.name);
    Result<PreparedClip> prepared = prepareClip(clip, file.mapping, segmentOptionsFor(settings));
    if (!prepared) {
      return prepared.error();
    }
    for (const std::string& warning : prepared->mapping().warnings) {
      impl.warnings.push_back(motion.name() + ": " + clip.name + ": " + warning);
    }
    impl.animations.push_back({std::move(prepared.value()), std::move(settings)});
  }
  const PreparedClip& first = impl.animations.front().prepared;
  impl.body = bodyProportions(first.clip().skeleton, first.mapping());
  return detail::Access::make<PreparedMotion>(std::move(impl));
}

} // namespace emotionize::api
