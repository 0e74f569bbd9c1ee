#pragma once
// Standard base64 (RFC 4648, with '=' padding), for embedding files in the player page.

#include <span>
#include <string>

namespace emotionize {

[[nodiscard]] std::string base64Encode(std::span<const unsigned char> bytes);

} // namespace emotionize
