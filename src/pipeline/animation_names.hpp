#pragma once
// The names of the animations in the outputs (--clip-name).
//
// An input animation's {name} is its own name; where the input gives none (BVH files, unnamed
// glTF animations) it is the input's stem, or "{stem}_{index}" when the file holds several
// animations. A variant is named by the pattern with {name}, {emotion} and {index} (the
// animation's 0-based position in the input); the default pattern is "{name}_{emotion}", except
// that a neutral variant keeps "{name}" when it is written on its own (in a --combine file the
// original animation already has that name, so neutral gets "{name}_neutral" there too).
// Animations named alike in two files then stay apart when both are imported into one scene.

#include <string>

#include "core/result.hpp"

namespace emotionize {

inline constexpr const char* kDefaultClipName = "{name}_{emotion}";

// Unknown placeholders and unbalanced braces are errors located at --clip-name.
[[nodiscard]] Status checkClipNamePattern(const std::string& pattern);

// {name} of animation `index` of `count`; `own` is the input's name for it ("" for none).
[[nodiscard]] std::string inputAnimationName(const std::string& own, const std::string& stem,
                                             int index, int count);

// `pattern` empty = the default rule above.
[[nodiscard]] std::string variantAnimationName(const std::string& pattern, const std::string& name,
                                               const std::string& emotion, int index,
                                               bool combined);

} // namespace emotionize
