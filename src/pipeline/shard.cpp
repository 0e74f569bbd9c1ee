#include "pipeline/shard.hpp"

#include <charconv>

namespace emotionize {
namespace {

bool parsePositive(const std::string& text, int& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && value > 0;
}

} // namespace

Result<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !parsePositive(text.substr(0, slash), shard.index) ||
      !parsePositive(text.substr(slash + 1), shard.count)) {
    return Error{"--shard",
                 "expected K/N with positive integers (for example 2/8), got '" + text + "'"};
  }
  if (shard.index > shard.count) {
    return Error{"--shard", "shard " + std::to_string(shard.index) + " of " +
                                std::to_string(shard.count) + " does not exist (K must be 1.." +
                                std::to_string(shard.count) + ")"};
  }
  return shard;
}

} // namespace emotionize
