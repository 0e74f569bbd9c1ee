#pragma once
// The shipped sample walk (samples/walk.bvh) as an analysis take, for the analysis tests.

#include <optional>
#include <utility>

#include <gtest/gtest.h>

#include "analysis/take.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {

inline Take sampleWalkTake() {
  Result<Take> take = loadTake(sourceDir() / "samples/walk.bvh", std::nullopt);
  EXPECT_TRUE(take.ok()) << (take.ok() ? "" : take.error().message());
  return std::move(take.value());
}

} // namespace emotionize::test
