#pragma once
// emotions/REFERENCE.md, generated from emotion/profile_schema.hpp: every key of an emotion
// profile with its type, default, range, unit, meaning and intensity rule. The checked-in
// file is compared with this text by a test; regenerate it with
//   build/emotionize-profile-reference > emotions/REFERENCE.md

#include <string>

namespace emotionize {

[[nodiscard]] std::string profileReferenceMarkdown();

} // namespace emotionize
