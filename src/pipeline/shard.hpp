#pragma once
// --shard K/N: the K-th of N deterministic slices of the sorted input list, so independent
// processes (GNU parallel, a Slurm array, Kubernetes indexed jobs) can split one batch without
// talking to each other. File i (0-based, in sorted order) belongs to shard (i mod N) + 1:
// round robin, so every shard gets a similar mix of long and short clips. The N shards are
// disjoint and together hold every file exactly once.

#include <cstddef>
#include <string>

#include "core/result.hpp"

namespace emotionize {

struct Shard {
  int index = 1; // 1..count
  int count = 1;

  [[nodiscard]] bool holds(std::size_t fileIndex) const {
    return static_cast<int>(fileIndex % static_cast<std::size_t>(count)) == index - 1;
  }
};

// "K/N" with 1 <= K <= N; errors say what was expected.
[[nodiscard]] Result<Shard> parseShard(const std::string& text);

} // namespace emotionize
