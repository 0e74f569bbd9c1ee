// Animation names in the outputs (pipeline/animation_names.hpp).

#include <gtest/gtest.h>

#include "pipeline/animation_names.hpp"

namespace emotionize {
namespace {

TEST(AnimationNames, InputNamesFallBackOnTheStem) {
  EXPECT_EQ(inputAnimationName("Walk", "robot", 3, 14), "Walk");
  EXPECT_EQ(inputAnimationName("", "walk", 0, 1), "walk");
  EXPECT_EQ(inputAnimationName("", "robot", 2, 3), "robot_2");
}

TEST(AnimationNames, DefaultIsNameUnderscoreEmotionAndNeutralKeepsTheNameAlone) {
  EXPECT_EQ(variantAnimationName("", "walk", "sad", 0, false), "walk_sad");
  EXPECT_EQ(variantAnimationName("", "walk", "neutral", 0, false), "walk");
  EXPECT_EQ(variantAnimationName("", "walk", "neutral", 0, true), "walk_neutral")
      << "a --combine file already holds the original as 'walk'";
}

TEST(AnimationNames, PatternsExpandEveryPlaceholder) {
  EXPECT_EQ(variantAnimationName("{emotion}/{name}#{index}", "Run", "angry", 4, false),
            "angry/Run#4");
  EXPECT_EQ(variantAnimationName("{name}", "Run", "neutral", 0, false), "Run");
}

TEST(AnimationNames, PatternsAreChecked) {
  EXPECT_TRUE(checkClipNamePattern("{name}-{emotion}-{index}"));
  const Status unknown = checkClipNamePattern("{stem}_{emotion}");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message(), "--clip-name: '{stem}_{emotion}': unknown placeholder "
                                       "'{stem}' (expected {name}, {emotion} or {index})");
  EXPECT_FALSE(checkClipNamePattern("{name"));
  EXPECT_FALSE(checkClipNamePattern(""));
}

} // namespace
} // namespace emotionize
