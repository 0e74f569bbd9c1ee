// The README's library section shows examples/apply_emotion.cpp whole; this keeps them equal.

#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "support/test_paths.hpp"

namespace emotionize {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ReadmeExample, TheReadmeShowsTheExampleAsItIs) {
  const std::string readme = readText(test::sourceDir() / "README.md");
  const std::string example = readText(test::sourceDir() / "examples/apply_emotion.cpp");
  ASSERT_FALSE(example.empty());
  EXPECT_NE(readme.find("```cpp\n" + example + "```\n"), std::string::npos)
      << "README.md's ```cpp block is not examples/apply_emotion.cpp: copy the file into it";
}

} // namespace
} // namespace emotionize
