// include/emotionize/apply.hpp: per animation the modifier chain (modify/chain.hpp), the
// constraints (modify/constraints.hpp) and the quality check (quality/), in processInput's
// order, so a variant's clips are the command line's.

#include <emotionize/apply.hpp>

#include "api/clip_data.hpp"
#include "api/handles.hpp"
#include "modify/chain.hpp"
#include "modify/constraints.hpp"
#include "pipeline/animation_names.hpp"
#include "quality/limits.hpp"
#include "quality/motion_quality.hpp"

namespace emotionize::api {
namespace {

emotionize::Domain internalDomain(Modifier modifier) {
  switch (modifier) {
  case Modifier::range: return emotionize::Domain::range;
  case Modifier::posture: return emotionize::Domain::posture;
  case Modifier::trunk: return emotionize::Domain::trunk;
  case Modifier::shoulders: return emotionize::Domain::shoulders;
  case Modifier::arms: return emotionize::Domain::arms;
  case Modifier::stride: return emotionize::Domain::stride;
  case Modifier::speed: break;
  }
  return emotionize::Domain::speed;
}

// "breach; breach" of one variant, or nothing.
std::string breachList(const MotionQuality& quality) {
  std::string list;
  for (const QualityBreach& breach : qualityBreaches(quality)) {
    list += (list.empty() ? "" : "; ") + describeBreach(breach);
  }
  return list;
}

} // namespace

const std::string& Variant::emotionName() const {
  return impl_->emotion;
}

std::size_t Variant::animationCount() const {
  return impl_->clips.size();
}

const std::string& Variant::animationName(std::size_t index) const {
  return impl_->names.at(index);
}

ClipData Variant::clip(std::size_t index) const {
  return toClipData(impl_->clips.at(index));
}

double Variant::durationRatio(std::size_t index) const {
  const EmotionSummary& summary = impl_->entries.at(index).summary;
  return summary.duration_before_s > 0.0 ? summary.duration_after_s / summary.duration_before_s
                                         : 1.0;
}

const std::vector<std::string>& Variant::warnings() const {
  return impl_->warnings;
}

Result<Variant> applyEmotion(const PreparedMotion& prepared, const Profile& profile,
                             const ApplyOptions& options) {
  const PreparedMotion::Impl& input = detail::Access::impl(prepared);
  const EmotionProfile& emotionProfile = detail::Access::impl(profile).profile;
  if (!options.clip_name.empty()) {
    if (Status pattern = checkClipNamePattern(options.clip_name); !pattern) {
      return pattern.error();
    }
  }
  ChainOptions chain;
  chain.intensity = options.intensity;
  chain.keep_path = options.keep_path;
  chain.domains.clear();
  for (const Modifier modifier : options.modifiers) {
    chain.domains.insert(internalDomain(modifier));
  }
  Variant::Impl variant{prepared, options.emotion_name, {}, {}, {}, {}};
  if (variant.emotion.empty()) {
    variant.emotion = emotionProfile.name;
  }
  const Motion::Impl& motion = detail::Access::impl(input.motion);
  for (std::size_t a = 0; a < input.animations.size(); ++a) {
    const PreparedAnimation& animation = input.animations[a];
    const PreparedClip& source = animation.prepared;
    ChainOptions animationChain = chain;
    animationChain.keep_path = chain.keep_path || animation.settings.keep_path.value_or(false);
    Result<EmotionResult> result = emotionize::applyEmotion(source, emotionProfile, animationChain);
    if (!result) {
      return Error{result.error().where,
                   "emotion '" + variant.emotion + "': " + result.error().what};
    }
    std::string name = variantAnimationName(options.clip_name, motion.animation_names[a],
                                            variant.emotion, static_cast<int>(a), false);
    ReportEmotion entry{variant.emotion, "", name, std::move(result->summary), {}, {}};
    if (options.constraints) {
      entry.constraints = applyConstraints(result->clip, source.clip(), result->warp,
                                           source.mapping(), source.segmentation(),
                                           animation.settings.effector_targets, result->stride);
    }
    MotionQuality quality = measureMotionQuality(source.clip(), result->clip, result->warp,
                                                 source.mapping(), source.segmentation());
    if (const std::string breaches = breachList(quality); !breaches.empty()) {
      const std::string where = motion.name + ": " + source.clip().name;
      if (options.quality_errors) {
        return Error{where, "motion quality: " + breaches};
      }
      variant.warnings.push_back(where + ": motion quality: " + breaches);
    }
    entry.quality = std::move(quality);
    variant.entries.push_back(std::move(entry));
    variant.clips.push_back(std::move(result->clip));
    variant.names.push_back(std::move(name));
  }
  return detail::Access::make<Variant>(std::move(variant));
}

} // namespace emotionize::api
