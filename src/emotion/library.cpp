#include "emotion/library.hpp"

#include <algorithm>

#include "build_config.hpp"

#include "core/bounded_file.hpp"
#include "emotion/closest_match.hpp"
#include "emotion/profile_parser.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidateDirs() {
  std::vector<fs::path> dirs;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    dirs.push_back(executable.parent_path() / ".." / "share" / "emotionize" / "emotions");
  }
  dirs.emplace_back(build::kSourceEmotionsDir);
  dirs.emplace_back(build::kInstalledEmotionsDir);
  return dirs;
}

bool isPath(const std::string& nameOrPath) {
  return nameOrPath.find('/') != std::string::npos || fs::path(nameOrPath).extension() == ".json";
}

std::vector<fs::path> shippedFiles() {
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::directory_iterator it(shippedEmotionsDir(), error), end; !error && it != end;
       it.increment(error)) {
    if (it->path().extension() == ".json") {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace

fs::path shippedEmotionsDir() {
  const std::vector<fs::path> dirs = candidateDirs();
  for (const fs::path& dir : dirs) {
    std::error_code error;
    if (fs::is_directory(dir, error)) {
      return dir.lexically_normal();
    }
  }
  return dirs.back();
}

Result<EmotionProfile> loadEmotionFile(const fs::path& path) {
  Result<FileBytes> bytes = readBoundedFile(path, kMaxConfigFileBytes, "an emotion profile");
  if (!bytes) {
    return bytes.error();
  }
  Result<EmotionProfile> profile = parseEmotionProfile(bytes->text(), path.string());
  if (profile) {
    profile->file = path;
  }
  return profile;
}

Result<EmotionProfile> loadEmotion(const std::string& nameOrPath) {
  if (isPath(nameOrPath)) {
    return loadEmotionFile(nameOrPath);
  }
  const fs::path file = shippedEmotionsDir() / (nameOrPath + ".json");
  std::error_code error;
  if (fs::is_regular_file(file, error)) {
    return loadEmotionFile(file);
  }
  std::vector<std::string> names;
  for (const fs::path& shipped : shippedFiles()) {
    names.push_back(shipped.stem().string());
  }
  std::string what = "unknown emotion '" + nameOrPath + "'";
  if (const auto suggestion = closestMatch(nameOrPath, names)) {
    what += "; did you mean '" + *suggestion + "'?";
  }
  std::string list;
  for (const std::string& name : names) {
    list += (list.empty() ? "" : ", ") + name;
  }
  what += " (shipped: " + (list.empty() ? "none found in " + shippedEmotionsDir().string() : list) +
          "; or give a path to a profile .json)";
  return Error{"--emotion", what};
}

std::vector<ShippedEmotion> listShippedEmotions() {
  std::vector<ShippedEmotion> out;
  for (const fs::path& file : shippedFiles()) {
    const Result<EmotionProfile> profile = loadEmotionFile(file);
    out.push_back({file.stem().string(),
                   profile ? profile->description : "invalid: " + profile.error().message(), file});
  }
  return out;
}

} // namespace emotionize
