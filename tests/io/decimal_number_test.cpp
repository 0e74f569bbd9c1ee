// parseDouble must agree with std::from_chars bit for bit (value, end pointer and error) on
// every input: the real numbers of every shared BVH file, hand-picked edge cases on both sides
// of the fast path's limits, and a deterministic pseudo-random sweep.

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/decimal_number.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

// Both parsers on [first, last); the value starts from the same sentinel so that "left
// unmodified" (errors) is compared too. Returns false (after reporting) on any difference.
bool sameAsFromChars(const char* first, const char* last) {
  constexpr double kSentinel = 12345.678;
  double expected = kSentinel;
  double actual = kSentinel;
  const std::from_chars_result want = std::from_chars(first, last, expected);
  const std::from_chars_result got = parseDouble(first, last, actual);
  if (want.ptr == got.ptr && want.ec == got.ec &&
      std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(actual)) {
    return true;
  }
  ADD_FAILURE() << "'" << std::string(first, std::min<size_t>(last - first, 60))
                << "': from_chars read " << want.ptr - first << " chars as " << expected
                << ", parseDouble " << got.ptr - first << " chars as " << actual;
  return false;
}

// The text alone (the parser must not look past its end) and followed by more text (so that
// word-at-a-time reads see what comes after the number).
bool sameAsFromChars(const std::string& text) {
  const std::string followed = text + " 1.5 -2.25 3";
  return sameAsFromChars(text.data(), text.data() + text.size()) &&
         sameAsFromChars(followed.data(), followed.data() + followed.size());
}

TEST(DecimalNumber, EdgeCasesMatchFromChars) {
  const std::vector<std::string> cases = {
      // Plain decimals as motion files write them.
      "0", "-0", "0.0", "-0.0000", "1", "-6.2023", "87.7332", "0.0333333", "0.008333", "90.0000",
      "-180.000000", "359.99999", "123456789", "0.1", "0.2", "0.3", "2.5", "1e0",
      // Forms without integer or fraction digits.
      ".5", "-.5", "5.", "-5.", "5.e3", ".5e-3", ".", "-.", "-", "", "e5", ".e5", "-e5",
      // Exponents.
      "1e5", "1E5", "1e+5", "1e-5", "-1.2e-05", "1.5E+10", "1e22", "1e23", "1e-22", "1e-23",
      "9007199254740992e22", "9007199254740993", "9007199254740992e-22", "1e", "1e+", "1e-", "1E",
      "1ex", "1e+x", "2e0001", "3e-0000022", "1e99999999999", "1e-99999999999", "0e999", "-0e-999",
      "0e1000000000000",
      // Long mantissas: at and beyond 19 digits, at and beyond 2^53.
      "1234567890123456789", "12345678901234567890", "9999999999999999999", "18446744073709551615",
      "18446744073709551616", "0.1234567890123456789", "0.12345678901234567890123",
      "4503599627370496.5", "9007199254740991", "9007199254740992", "9007199254740993.0",
      "00000000000000000001", "0.00000000000000000001", "1.00000000000000000000000001",
      "123456789012345678901234567890", "2.2250738585072014e-308", "4.9e-324", "1e-400",
      "1.7976931348623157e308", "1.8e308", "-1e309", "3.4e38", "3.5e38",
      // Not numbers, or numbers followed by something else.
      "+5", "++5", "+-5", "--5", "-+5", "inf", "-inf", "INF", "infinity", "nan", "-nan", "nan(123)",
      "0x1p3", "0x10", "1,5", "1.5.5", "1..5", "12abc", "1 2", "1\t", "1\n", "-6.2023 ", "9.",
      "0.000000"};
  for (const std::string& text : cases) {
    EXPECT_TRUE(sameAsFromChars(text));
  }
}

// Every whitespace-separated token of every shared BVH, parsed as the lexer does: from the token
// to the end of the text, so the end pointer is compared as well.
TEST(DecimalNumber, EverySharedBvhTokenMatchesFromChars) {
  EMOTIONIZE_REQUIRE_SHARED("bvh");
  size_t files = 0;
  size_t tokens = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::sharedData(""))) {
    if (entry.path().extension() != ".bvh") {
      continue;
    }
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const char* p = text.data();
    const char* const end = p + text.size();
    size_t failures = 0;
    while (p != end && failures < 5) {
      if (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') {
        ++p;
        continue;
      }
      failures += sameAsFromChars(p, end) ? 0 : 1;
      ++tokens;
      while (p != end && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) {
        ++p;
      }
    }
    EXPECT_EQ(failures, 0U) << entry.path();
    ++files;
  }
  EXPECT_GT(files, 10U);
  EXPECT_GT(tokens, 1000000U);
}

// Random decimal strings of every shape the grammar allows (and a few it does not), plus random
// doubles printed at every precision.
TEST(DecimalNumber, RandomSweepMatchesFromChars) {
  std::mt19937_64 random(20261212); // fixed seed: the same strings on every run
  const auto below = [&](std::uint64_t n) { return random() % n; };
  const auto digits = [&](std::string& out, std::uint64_t count) {
    for (std::uint64_t i = 0; i < count; ++i) {
      out += static_cast<char>('0' + below(10));
    }
  };
  size_t failures = 0;
  for (int i = 0; i < 200000 && failures < 10; ++i) {
    std::string text;
    if (below(2) == 0) {
      text += '-';
    }
    digits(text, below(4) == 0 ? below(25) : below(6));
    if (below(4) != 0) {
      text += '.';
      digits(text, below(4) == 0 ? below(25) : below(8));
    }
    if (below(5) == 0) {
      text += below(2) == 0 ? 'e' : 'E';
      const std::uint64_t sign = below(3);
      text += sign == 0 ? "" : sign == 1 ? "+" : "-";
      digits(text, below(4));
    }
    if (below(20) == 0) {
      text += "x";
    }
    failures += sameAsFromChars(text) ? 0 : 1;
  }
  std::array<char, 64> buffer{};
  for (int i = 0; i < 100000 && failures < 10; ++i) {
    const double magnitude =
        std::ldexp(static_cast<double>(random() >> 11), static_cast<int>(below(80)) - 60);
    const double value = below(2) == 0 ? magnitude : -magnitude;
    const int precision = static_cast<int>(below(20));
    const char* format = below(2) == 0 ? "%.*f" : "%.*e";
    const int length = std::snprintf(buffer.data(), buffer.size(), format, precision, value);
    failures += sameAsFromChars(buffer.data(), buffer.data() + length) ? 0 : 1;
  }
  EXPECT_EQ(failures, 0U);
}

} // namespace
} // namespace emotionize
