// include/emotionize/profile.hpp over emotion/library.hpp and emotion/profile_parser.hpp.

#include <emotionize/profile.hpp>

#include "api/handles.hpp"
#include "emotion/library.hpp"
#include "emotion/profile_parser.hpp"

namespace emotionize::api {
namespace {

Result<Profile> wrap(Result<EmotionProfile> profile) {
  if (!profile) {
    return profile.error();
  }
  return detail::Access::make<Profile>({std::move(profile.value())});
}

} // namespace

const std::string& Profile::name() const {
  return impl_->profile.name;
}

const std::string& Profile::description() const {
  return impl_->profile.description;
}

Result<Profile> loadProfileFile(const std::filesystem::path& path) {
  return wrap(loadEmotionFile(path));
}

Result<Profile> parseProfile(std::string_view json, const std::string& name) {
  return wrap(parseEmotionProfile(json, name));
}

Result<Profile> shippedProfile(const std::string& name) {
  return wrap(loadEmotion(name));
}

Result<Profile> shippedProfile(const std::string& name, const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / (name + ".json");
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    return Error{file.string(), "no shipped profile '" + name + "' in " + folder.string()};
  }
  return loadProfileFile(file);
}

std::filesystem::path shippedProfilesFolder() {
  return shippedEmotionsDir();
}

std::vector<ShippedProfile> listShippedProfiles() {
  std::vector<ShippedProfile> out;
  for (ShippedEmotion& shipped : listShippedEmotions()) {
    out.push_back(
        {std::move(shipped.name), std::move(shipped.description), std::move(shipped.path)});
  }
  return out;
}

} // namespace emotionize::api
