#pragma once
// Text files built into the executable (cmake/preview_assets.cmake): three.js's module build,
// its GLTFLoader and OrbitControls with the helpers they import, three.js's licence, and the
// player page's own script and style (src/preview/player.js, player.css).

#include <span>
#include <string_view>

namespace emotionize {

struct EmbeddedAsset {
  std::string_view name; // "three.module.js"
  std::string_view text;
};

[[nodiscard]] std::span<const EmbeddedAsset> embeddedAssets();

// The text of the asset called `name`; empty when there is none.
[[nodiscard]] std::string_view embeddedAsset(std::string_view name);

} // namespace emotionize
