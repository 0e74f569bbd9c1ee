#pragma once
// The player page ({stem}.preview.html): one self-contained HTML file that works offline from
// disk. It holds three.js (embedded in the executable, preview/embedded_assets.hpp), the
// player's script and style, and every row of the PreviewInput as its glTF file (base64) with
// its periods and foot contacts in its own time, so the browser plays the source and the
// variants side by side on one clock (src/preview/player.js says what the page does).
//
// A page whose embedded glTF files would exceed kMaxPlayerGltfBytes together is refused: a
// browser would take minutes to decode it, or give up.

#include <cstddef>
#include <string>

#include "core/result.hpp"
#include "preview/preview_input.hpp"

namespace emotionize {

inline constexpr std::size_t kMaxPlayerGltfBytes = std::size_t{64} << 20; // 64 MiB

// Errors: no rows, or the rows' glTF files above the limit (the message gives both sizes).
[[nodiscard]] Result<std::string> buildPlayerPage(const PreviewInput& input);

} // namespace emotionize
