#include "preview/embedded_assets.hpp"

namespace emotionize {

std::string_view embeddedAsset(std::string_view name) {
  for (const EmbeddedAsset& asset : embeddedAssets()) {
    if (asset.name == name) {
      return asset.text;
    }
  }
  return {};
}

} // namespace emotionize
