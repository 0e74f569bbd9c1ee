#include "pipeline/convert_plan.hpp"

#include <algorithm>
#include <cctype>

namespace emotionize {

GltfContainer containerFor(const std::filesystem::path& input, const ConvertPlan& plan) {
  if (plan.container) {
    return *plan.container;
  }
  std::string extension = input.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" ? GltfContainer::gltf : GltfContainer::glb;
}

const char* extensionOf(GltfContainer container) {
  return container == GltfContainer::gltf ? "gltf" : "glb";
}

} // namespace emotionize
