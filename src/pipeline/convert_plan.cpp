#include "pipeline/convert_plan.hpp"

#include <algorithm>
#include <cctype>

namespace emotionize {

OutputFormat outputFormatFor(const std::filesystem::path& input, const ConvertPlan& plan) {
  if (plan.format) {
    return *plan.format;
  }
  std::string extension = input.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" ? OutputFormat::gltf : OutputFormat::glb;
}

const char* extensionOf(OutputFormat format) {
  switch (format) {
  case OutputFormat::gltf: return "gltf";
  case OutputFormat::bvh: return "bvh";
  case OutputFormat::glb: break;
  }
  return "glb";
}

} // namespace emotionize
