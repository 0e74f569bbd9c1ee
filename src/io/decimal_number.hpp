#pragma once
// parseDouble: std::from_chars(first, last, value) for doubles (chars_format::general), with the
// same result in every case (value bits, ptr and ec), but cheap for the short decimals that
// motion files are made of ("-6.2023", "0.0333333", "1.5e-3").
//
// Fast path (Clinger): the digits go into a 64-bit integer m with a decimal exponent k. When
// there are at most 19 digits, m <= 2^53 and |k| <= 22, both m and 10^|k| are exact doubles, so
// m * 10^k or m / 10^-k is one IEEE operation and therefore the correctly rounded value, which is
// exactly what std::from_chars returns. parseDouble itself (inline) reads the common short form
// with two 8-byte word reads; parseDoubleGeneral (out of line) takes any length and exponents.
// Everything else (more digits, larger exponents, "inf", "nan", no digits, a dangling exponent
// such as "1e+") goes to std::from_chars itself.
// Assumes the default rounding mode (round to nearest), as the rest of the program does.

#include <array>
#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace emotionize {

// parseDouble's general case (any length of digits, exponents), out of line: Clinger's fast
// path when it applies, std::from_chars otherwise.
std::from_chars_result parseDoubleGeneral(const char* first, const char* last, double& value);

namespace decimal_detail {

inline constexpr std::array<double, 23> kPowersOfTen = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline bool isDigit(char c) {
  return static_cast<unsigned char>(c - '0') < 10;
}

// Word-at-a-time digit reading (a byte loop costs about 12 instructions per digit). The word
// functions below assume a little-endian load (the first character in the lowest byte); callers
// use them only on little-endian hosts.
inline std::uint64_t load8(const char* p) {
  std::uint64_t word = 0;
  std::memcpy(&word, p, sizeof word);
  return word;
}
constexpr std::uint64_t kOnes = 0x0101010101010101;

// The bytes of `word` minus '0'. A byte below '0' borrows from the byte after it, which lies past
// the leading digits, the only bytes the functions below use.
inline std::uint64_t digitValues(std::uint64_t word) {
  return word - 0x30 * kOnes;
}
// How many of the 8 bytes are leading digits, given digitValues: a byte is a digit when its value
// is at most 9, that is when neither it nor it + 0x76 has the top bit set. Carries out of a byte
// only reach the bytes after it.
inline int leadingDigits(std::uint64_t values) {
  const std::uint64_t nonDigits = (values | (values + 0x76 * kOnes)) & (0x80 * kOnes);
  return std::countr_zero(nonDigits) / 8; // 8 when all are digits
}
// The number written by the n (1 to 8) digit values in the low bytes of `values`.
inline std::uint64_t digitsNumber(std::uint64_t values, int n) {
  // Move the n digits to the top bytes: the bytes below become leading zeros.
  std::uint64_t v = values << (8 * (8 - n));
  // Pairs, then quadruples, then all eight (first digit in the lowest byte).
  v = (v * 10) + (v >> 8);
  constexpr std::uint64_t kMask = 0x000000FF000000FF;
  constexpr std::uint64_t kMul1 = 100 + (1000000ULL << 32);
  constexpr std::uint64_t kMul2 = 1 + (10000ULL << 32);
  return (((v & kMask) * kMul1) + (((v >> 16) & kMask) * kMul2)) >> 32;
}

} // namespace decimal_detail

// Inline: readers call it once per value. Takes "[-]digits[.digits]" with 1 to 7 digits before
// the point, at most 8 digits in all, no exponent and 16 readable bytes after the sign: the
// digits of both sides are joined into one word and converted at once. Everything else goes to
// parseDoubleGeneral.
inline std::from_chars_result parseDouble(const char* first, const char* last, double& value) {
  using namespace decimal_detail;
  const bool negative = first != last && *first == '-';
  const char* const p = first + (negative ? 1 : 0);
  if (std::endian::native == std::endian::little && last - p >= 16) {
    const std::uint64_t whole = digitValues(load8(p));
    const int wholeDigits = leadingDigits(whole);
    if (wholeDigits > 0 && wholeDigits < 8) {
      std::uint64_t digits = whole & ((1ULL << (8 * wholeDigits)) - 1);
      int fractionDigits = 0;
      const char* q = p + wholeDigits;
      if (*q == '.') {
        const std::uint64_t fraction = digitValues(load8(q + 1)); // within the 16 bytes
        fractionDigits = leadingDigits(fraction);
        digits |= fraction << (8 * wholeDigits); // bytes past the 8th digit are shifted out
        q += 1 + fractionDigits;
      }
      const int count = wholeDigits + fractionDigits;
      // At most 8 digits: the mantissa is below 10^8, and 10^fractionDigits <= 10^7.
      if (count <= 8 && *q != 'e' && *q != 'E') {
        const double magnitude = static_cast<double>(digitsNumber(digits, count)) /
                                 kPowersOfTen[static_cast<std::size_t>(fractionDigits)];
        value = negative ? -magnitude : magnitude;
        return {q, std::errc()};
      }
    }
  }
  return parseDoubleGeneral(first, last, value);
}

} // namespace emotionize
