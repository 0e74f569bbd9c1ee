// --shard K/N: parsing, and that the N slices are disjoint and cover every file once.

#include <gtest/gtest.h>

#include "pipeline/shard.hpp"

namespace emotionize {
namespace {

TEST(ShardTest, ParsesKOverN) {
  auto shard = parseShard("2/3");
  ASSERT_TRUE(shard.ok());
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 3);
}

TEST(ShardTest, RejectsMalformedAndOutOfRange) {
  for (const char* text : {"", "3", "0/3", "1/0", "a/3", "1/3x", "-1/3", "1/-3"}) {
    auto shard = parseShard(text);
    ASSERT_FALSE(shard.ok()) << text;
    EXPECT_EQ(shard.error().message(), std::string("--shard: expected K/N with positive integers "
                                                   "(for example 2/8), got '") +
                                           text + "'");
  }
  auto tooBig = parseShard("4/3");
  ASSERT_FALSE(tooBig.ok());
  EXPECT_EQ(tooBig.error().message(), "--shard: shard 4 of 3 does not exist (K must be 1..3)");
}

TEST(ShardTest, SlicesAreDisjointAndCoverEveryFile) {
  for (int count = 1; count <= 5; ++count) {
    for (std::size_t file = 0; file < 23; ++file) {
      int owners = 0;
      for (int index = 1; index <= count; ++index) {
        owners += Shard{index, count}.holds(file) ? 1 : 0;
      }
      EXPECT_EQ(owners, 1) << "file " << file << " of " << count << " shards";
    }
  }
}

} // namespace
} // namespace emotionize
