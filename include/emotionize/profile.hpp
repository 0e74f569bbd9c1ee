#pragma once
// emotionize public API: emotion profiles. A profile says how an emotion changes motion (speed,
// range, posture); every key, its unit, range and default is in emotions/REFERENCE.md. Parsing
// is strict: an unknown key, a wrong type or a value out of range is an error naming the source
// and the JSON pointer ("sad.json: /range/scale_B: expected a number in [0, 4], got 7"). Nothing
// is clamped.
//
// The shipped profiles (neutral, angry, sad, happy) are read from the first folder that exists
// of: <the executable's folder>/../share/emotionize/emotions (an installed tool), the source
// tree's emotions/ (a build tree), the configured install prefix's share/emotionize/emotions
// (a program linking the installed library); or from the folder the caller names.
//
// A Profile is immutable and cheap to copy; safe to share between threads.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <emotionize/result.hpp>

namespace emotionize::api {

namespace detail {
struct Access;
} // namespace detail

class Profile {
public:
  [[nodiscard]] const std::string& name() const;        // the profile's "name"
  [[nodiscard]] const std::string& description() const; // its "description"

  struct Impl; // opaque: defined inside the library

private:
  Profile() = default; // made by the library only
  std::shared_ptr<const Impl> impl_;
  friend struct detail::Access;
};

struct ShippedProfile {
  std::string name; // "sad"
  std::string description;
  std::filesystem::path path;
};

// A profile file; errors name the file.
[[nodiscard]] Result<Profile> loadProfileFile(const std::filesystem::path& path);

// Profile JSON text; `name` names it in errors ("proud.json").
[[nodiscard]] Result<Profile> parseProfile(std::string_view json, const std::string& name);

// A shipped profile by name ("sad"); an unknown name lists the shipped ones and suggests the
// closest. A name containing '/' or ending in ".json" is read as a path, as the command line's
// --emotion does.
[[nodiscard]] Result<Profile> shippedProfile(const std::string& name);

// The same from the profiles in `folder` (<folder>/<name>.json).
[[nodiscard]] Result<Profile> shippedProfile(const std::string& name,
                                             const std::filesystem::path& folder);

// The folder shippedProfile(name) reads.
[[nodiscard]] std::filesystem::path shippedProfilesFolder();

// The shipped profiles sorted by name; one that does not parse is listed with its error as its
// description.
[[nodiscard]] std::vector<ShippedProfile> listShippedProfiles();

} // namespace emotionize::api
