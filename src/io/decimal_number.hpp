#pragma once
// parseDouble: std::from_chars(first, last, value) for doubles (chars_format::general), with the
// same result in every case (value bits, ptr and ec), but cheap for the short decimals that
// motion files are made of ("-6.2023", "0.0333333", "1.5e-3").
//
// Fast path (Clinger): the digits go into a 64-bit integer m with a decimal exponent k. When
// there are at most 19 digits, m <= 2^53 and |k| <= 22, both m and 10^|k| are exact doubles, so
// m * 10^k or m / 10^-k is one IEEE operation and therefore the correctly rounded value, which is
// exactly what std::from_chars returns. Everything else (more digits, larger exponents, "inf",
// "nan", no digits, a dangling exponent such as "1e+") goes to std::from_chars itself.
// Assumes the default rounding mode (round to nearest), as the rest of the program does.

#include <array>
#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace emotionize {

// The slow path: std::from_chars on the same characters (out of line, rarely taken).
std::from_chars_result parseDoubleFallback(const char* first, const char* last, double& value);

namespace decimal_detail {

inline constexpr std::array<double, 23> kPowersOfTen = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr std::array<std::uint64_t, 9> kIntegerPowersOfTen = {
    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

inline bool isDigit(char c) {
  return static_cast<unsigned char>(c - '0') < 10;
}

// The leading digits among the 8 bytes at p (a little-endian load): how many, and their value.
// Word-at-a-time, since a byte loop costs about 12 instructions per digit.
struct DigitRun {
  int count;
  std::uint64_t value;
};
inline DigitRun digitRun8(const char* p) {
  constexpr std::uint64_t kOnes = 0x0101010101010101;
  constexpr std::uint64_t kHighNibbles = 0xF0F0F0F0F0F0F0F0;
  std::uint64_t chunk = 0;
  std::memcpy(&chunk, p, sizeof chunk);
  // A byte is a digit when its high nibble is 3 and adding 6 keeps it 3 (low nibble <= 9). A
  // carry out of a byte >= 0xFA can only corrupt the bytes after it, past the leading digits.
  const std::uint64_t nibbles =
      (chunk & kHighNibbles) | (((chunk + 6 * kOnes) & kHighNibbles) >> 4);
  const std::uint64_t nonDigits = nibbles ^ (0x33 * kOnes);
  const int count = nonDigits == 0 ? 8 : std::countr_zero(nonDigits) / 8;
  if (count == 0) {
    return {0, 0};
  }
  // Digit values with the run moved to the top bytes: the bytes below become leading zeros.
  // Borrows from non-digit bytes only reach the bytes after them, which the shift drops.
  std::uint64_t v = (chunk - 0x30 * kOnes) << (8 * (8 - count));
  // Pairs, then quadruples, then all eight (first digit in the lowest byte).
  v = (v * 10) + (v >> 8);
  constexpr std::uint64_t kMask = 0x000000FF000000FF;
  constexpr std::uint64_t kMul1 = 100 + (1000000ULL << 32);
  constexpr std::uint64_t kMul2 = 1 + (10000ULL << 32);
  v = (((v & kMask) * kMul1) + (((v >> 16) & kMask) * kMul2)) >> 32;
  return {count, v};
}

// Appends the digits at p to mantissa (mantissa * 10^n + digits; it wraps when too long, which
// the caller's digit count catches), moves p past them and returns n.
inline long appendDigits(const char*& p, const char* last, std::uint64_t& mantissa) {
  long count = 0;
  if constexpr (std::endian::native == std::endian::little) {
    while (last - p >= 8) {
      const DigitRun run = digitRun8(p);
      mantissa = mantissa * kIntegerPowersOfTen[static_cast<std::size_t>(run.count)] + run.value;
      p += run.count;
      count += run.count;
      if (run.count < 8) {
        return count;
      }
    }
  }
  while (p != last && isDigit(*p)) {
    mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
    ++p;
    ++count;
  }
  return count;
}

} // namespace decimal_detail

// Inline: readers call it once per value.
inline std::from_chars_result parseDouble(const char* first, const char* last, double& value) {
  using namespace decimal_detail;
  constexpr long kMaxDigits = 19;                         // 10^19 - 1 fits in 64 bits
  constexpr std::uint64_t kMaxExactMantissa = 1ULL << 53; // every integer up to it is a double
  constexpr int kMaxExponent = 22;                        // 10^22 is the largest exact power
  // Caps the exponent's own digits so that it cannot overflow; anything larger falls back.
  constexpr int kExponentCap = 1000;

  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) {
    ++p;
  }
  std::uint64_t mantissa = 0;
  long digits = appendDigits(p, last, mantissa);
  int exponent = 0;
  if (p != last && *p == '.') {
    ++p;
    const long fraction = appendDigits(p, last, mantissa);
    digits += fraction;
    exponent = -static_cast<int>(fraction);
  }
  if (digits == 0 || digits > kMaxDigits || mantissa > kMaxExactMantissa) {
    return parseDoubleFallback(first, last, value);
  }
  if (p != last && (*p == 'e' || *p == 'E')) {
    const char* q = p + 1;
    const bool negativeExponent = q != last && *q == '-';
    if (q != last && (*q == '-' || *q == '+')) {
      ++q;
    }
    if (q == last || !isDigit(*q)) {
      return parseDoubleFallback(first, last, value); // "1e", "1e+": the 'e' is not part of it
    }
    int written = 0;
    while (q != last && isDigit(*q)) {
      if (written < kExponentCap) {
        written = written * 10 + (*q - '0');
      }
      ++q;
    }
    exponent += negativeExponent ? -written : written;
    p = q;
  }
  if (exponent < -kMaxExponent || exponent > kMaxExponent) {
    return parseDoubleFallback(first, last, value);
  }
  const auto m = static_cast<double>(mantissa);
  const double magnitude = exponent < 0 ? m / kPowersOfTen[static_cast<std::size_t>(-exponent)]
                                        : m * kPowersOfTen[static_cast<std::size_t>(exponent)];
  value = negative ? -magnitude : magnitude;
  return {p, std::errc()};
}

} // namespace emotionize
