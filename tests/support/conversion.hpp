#pragma once
// Input -> glTF conversion for tests of the writer on real files: reads a BVH or glTF input
// with the project's readers and writes it unchanged (no emotion) with writeGltf.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/bvh_reader.hpp"
#include "io/gltf_reader.hpp"
#include "io/gltf_writer.hpp"

namespace emotionize::test {

// Every file under `folder` (recursively) whose extension is one of `extensions`, sorted.
inline std::vector<std::filesystem::path> filesUnder(const std::filesystem::path& folder,
                                                     const std::vector<std::string>& extensions) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (entry.is_regular_file() &&
        std::find(extensions.begin(), extensions.end(), extension) != extensions.end()) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline Result<MotionFile> readMotion(const std::filesystem::path& input) {
  return input.extension() == ".bvh" ? readBvh(input, BvhReadOptions{}) : readGltf(input);
}

// Writes `motion` to outFolder/<stem>.<gltf|glb> and returns that path.
inline Result<std::filesystem::path> writeMotion(const MotionFile& motion,
                                                 const std::filesystem::path& outFolder,
                                                 GltfContainer container) {
  const std::filesystem::path out =
      outFolder /
      (motion.path.stem().string() + (container == GltfContainer::glb ? ".glb" : ".gltf"));
  const Status status = writeGltf(out, motion.clips, motion.gltf.get(), {container, true, {}, {}});
  if (!status.ok()) {
    return status.error();
  }
  return out;
}

// A fresh folder under the system's temporary folder, removed when the object goes.
class ScratchFolder {
public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("emotionize-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

} // namespace emotionize::test
