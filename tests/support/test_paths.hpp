#pragma once
// Where tests find their data. Third-party data lives in ../shared/data beside the checkout and
// is never copied into the repository; tests that need it skip with a clear message when it is
// absent.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "test_config.hpp"

namespace emotionize::test {

inline std::filesystem::path testData(const std::string& relative) {
  return std::filesystem::path(EMOTIONIZE_TEST_DATA_DIR) / relative;
}

inline std::filesystem::path sharedData(const std::string& relative) {
  return std::filesystem::path(EMOTIONIZE_SHARED_DATA_DIR) / relative;
}

inline std::filesystem::path sourceDir() {
  return EMOTIONIZE_SOURCE_DIR;
}

} // namespace emotionize::test

// Skips the current test when ../shared/data (or one file of it) is not there.
#define EMOTIONIZE_REQUIRE_SHARED(relative)                                                        \
  do {                                                                                             \
    if (!std::filesystem::exists(::emotionize::test::sharedData(relative))) {                      \
      GTEST_SKIP() << "shared test data not found: " << ::emotionize::test::sharedData(relative)   \
                   << " (clone with ../shared beside the checkout to run this test)";              \
    }                                                                                              \
  } while (false)
