#pragma once
// emotionize public API: one emotion applied to every animation of a PreparedMotion.
//
// The modifier chain runs in a fixed order: range (rotation amplitude per joint category about
// each period's mean pose), posture (anatomical offsets in the character frame), speed (a
// monotone time warp per period that keeps the poses). Then, unless switched off, the
// constraints keep planted feet where the time-warped source put them and hold the character
// file's effector targets. Last, the variant's motion quality is measured against its source;
// a breach (a lurch, a leg spinning, a knee past straight, a foot through the floor or
// sliding, a broken loop) is a warning in warnings(), or with quality_errors the error.
//
// Intensity scales the profile from the identity: 0 gives the input's motion back (within
// 1e-6), 1 the profile, 2 exaggerates; values outside [0, 2] are errors.
//
// The input is not changed; applying distinct emotions (or one emotion with distinct options)
// to one PreparedMotion from several threads at once is safe. A Variant is immutable and cheap
// to copy.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <emotionize/clip.hpp>
#include <emotionize/prepare.hpp>
#include <emotionize/profile.hpp>
#include <emotionize/result.hpp>

namespace emotionize::api {

// The chain's modifiers (README, "How it works"); they run in the chain's fixed order whatever
// the order given here. stride acts on locomotion only.
enum class Modifier { range, posture, trunk, shoulders, arms, stride, speed };

struct ApplyOptions {
  double intensity = 1.0; // [0, 2]
  std::vector<Modifier> modifiers = {Modifier::range,     Modifier::posture, Modifier::trunk,
                                     Modifier::shoulders, Modifier::arms,    Modifier::stride,
                                     Modifier::speed};
  bool constraints = true;     // keep planted feet and effector targets
  bool keep_path = false;      // the stride keeps the source's root path and footprints
  bool quality_errors = false; // a motion-quality breach fails the call
  // The emotion's name in animation names and the report; empty = the profile's name.
  std::string emotion_name;
  // Animation names; placeholders {name} {emotion} {index}; empty = "{name}_{emotion}" (a
  // neutral variant keeps "{name}"), as the command line's --clip-name.
  std::string clip_name;
};

class Variant {
public:
  [[nodiscard]] const std::string& emotionName() const;
  [[nodiscard]] std::size_t animationCount() const;
  [[nodiscard]] const std::string& animationName(std::size_t index) const; // "walk_sad"
  [[nodiscard]] ClipData clip(std::size_t index) const; // the variant's motion, as plain data
  // Its duration over the source's (below 1: faster), for animation `index`.
  [[nodiscard]] double durationRatio(std::size_t index) const;
  [[nodiscard]] const std::vector<std::string>& warnings() const; // motion-quality breaches

  struct Impl; // opaque: defined inside the library

private:
  Variant() = default; // made by the library only
  std::shared_ptr<const Impl> impl_;
  friend struct detail::Access;
};

[[nodiscard]] Result<Variant> applyEmotion(const PreparedMotion& prepared, const Profile& profile,
                                           const ApplyOptions& options = {});

} // namespace emotionize::api
