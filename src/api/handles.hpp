#pragma once
// What the public API's handles hold (include/emotionize/*.hpp declare them with a private
// Impl): the modules' own types, so the API converts nothing on the way through. Only src/api
// sees these; detail::Access is the one friend of every handle.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <emotionize/apply.hpp>
#include <emotionize/character.hpp>
#include <emotionize/motion.hpp>
#include <emotionize/prepare.hpp>
#include <emotionize/profile.hpp>

#include "emotion/prepared_clip.hpp"
#include "emotion/profile.hpp"
#include "io/body_mesh.hpp"
#include "io/motion_file.hpp"
#include "mapping/character_file.hpp"
#include "pipeline/report.hpp"

namespace emotionize::api {

struct Character::Impl {
  CharacterFile file;
};

struct Motion::Impl {
  MotionFile file; // turned upright, sparse clips resampled
  std::string name;
  bool from_clips = false;
  std::optional<nlohmann::ordered_json> orientation; // the report's input.orientation
  std::vector<std::string> animation_names;          // {name} of each animation
};

struct Profile::Impl {
  EmotionProfile profile;
};

// One animation through every emotion.
struct PreparedAnimation {
  PreparedClip prepared;
  AnimationSettings settings; // from the character file
};

struct PreparedMotion::Impl {
  Motion motion;
  std::vector<PreparedAnimation> animations;
  BodyProportions body; // the procedural body's, from the first animation
  std::vector<std::string> warnings;
};

struct Variant::Impl {
  PreparedMotion prepared;
  std::string emotion;
  std::vector<Clip> clips;            // one per animation
  std::vector<std::string> names;     // each clip's animation name in the output
  std::vector<ReportEmotion> entries; // the report's, without the output file
  std::vector<std::string> warnings;
};

namespace detail {

struct Access {
  template <class Handle> static const typename Handle::Impl& impl(const Handle& handle) {
    return *handle.impl_;
  }
  template <class Handle> static Handle make(typename Handle::Impl impl) {
    Handle handle;
    handle.impl_ = std::make_shared<const typename Handle::Impl>(std::move(impl));
    return handle;
  }
};

} // namespace detail

} // namespace emotionize::api
