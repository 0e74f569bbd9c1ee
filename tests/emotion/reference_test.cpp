#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "emotion/profile_schema.hpp"
#include "emotion/reference.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

TEST(Reference, CheckedInFileMatchesTheCode) {
  const auto path = test::sourceDir() / "emotions" / "REFERENCE.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing " << path;
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), profileReferenceMarkdown())
      << path << " is out of date; regenerate it with\n"
      << "  build/emotionize-profile-reference > emotions/REFERENCE.md";
}

TEST(Reference, ListsEveryKeyOfTheSchema) {
  const std::string reference = profileReferenceMarkdown();
  for (const ProfileKey& key : profileSchema()) {
    EXPECT_NE(reference.find("| `" + key.path + "` |"), std::string::npos) << key.path;
  }
}

} // namespace
} // namespace emotionize
