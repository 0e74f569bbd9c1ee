#include "io/motion_reader.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "io/fbx_reader.hpp"
#include "io/gltf_reader.hpp"

namespace emotionize {

namespace {

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

} // namespace

Result<MotionFile> readMotionFile(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string extension = lowercaseExtension(path);
  if (extension == ".bvh") {
    return readBvh(path, options.bvh);
  }
  if (extension == ".gltf" || extension == ".glb") {
    return readGltf(path);
  }
  if (extension == ".fbx" || extension == ".dae") {
    return readFbx(path);
  }
  const std::string found =
      extension.empty() ? "no extension" : "'" + path.extension().string() + "'";
  return Error{path.string(), "expected a .bvh, .gltf, .glb, .fbx or .dae file, found " + found};
}

} // namespace emotionize
