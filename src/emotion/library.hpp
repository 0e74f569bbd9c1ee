#pragma once
// The shipped emotion profiles (emotions/*.json) and user profiles given by path.
//
// Lookup of a name ("sad"): <directory of the executable>/../share/emotionize/emotions/sad.json
// (an installed tool), then build::kSourceEmotionsDir (the source tree's emotions/, from the
// generated build_config.hpp), then build::kInstalledEmotionsDir (the configured install
// prefix's, for a program linking the installed library). Anything containing a '/' or ending in
// ".json" is a path to a profile file.

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "emotion/profile.hpp"

namespace emotionize {

struct ShippedEmotion {
  std::string name; // the file's stem, as given to --emotion
  std::string description;
  std::filesystem::path path;
};

// The folder the shipped profiles are read from (the first candidate that exists).
[[nodiscard]] std::filesystem::path shippedEmotionsDir();

// A file's profile; errors name the file (and JSON pointer).
[[nodiscard]] Result<EmotionProfile> loadEmotionFile(const std::filesystem::path& path);

// "sad" -> the shipped sad.json; "./my/proud.json" -> that file. An unknown name lists the
// shipped ones and suggests the closest.
[[nodiscard]] Result<EmotionProfile> loadEmotion(const std::string& nameOrPath);

// Shipped profiles sorted by name, for --list-emotions. A shipped file that does not parse is
// listed with its error as description, so the listing never hides it.
[[nodiscard]] std::vector<ShippedEmotion> listShippedEmotions();

} // namespace emotionize
