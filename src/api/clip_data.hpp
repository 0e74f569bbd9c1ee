#pragma once
// The public plain-data clip (include/emotionize/clip.hpp) to and from the canonical Clip
// (core/clip.hpp): the same numbers, quaternions reordered between x, y, z, w and GLM's.

#include <emotionize/clip.hpp>
#include <emotionize/result.hpp>

#include "core/clip.hpp"

namespace emotionize::api {

[[nodiscard]] ClipData toClipData(const Clip& clip);

// Checks clip.hpp's rules (Clip::validate, with `where` naming the clip in errors); rotation
// tracks are made hemisphere-continuous first.
[[nodiscard]] Result<Clip> fromClipData(ClipData data, const std::string& where);

} // namespace emotionize::api
