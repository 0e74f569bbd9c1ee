#include "io/decimal_number.hpp"

namespace emotionize {

namespace {

using decimal_detail::digitsNumber;
using decimal_detail::digitValues;
using decimal_detail::isDigit;
using decimal_detail::kPowersOfTen;
using decimal_detail::leadingDigits;
using decimal_detail::load8;

// Appends the digits at p to mantissa (mantissa * 10^n + digits; it wraps when too long, which
// the caller's digit count catches), moves p past them and returns n.
long appendDigits(const char*& p, const char* last, std::uint64_t& mantissa) {
  constexpr std::uint64_t kHundredMillion = 100000000;
  long count = 0;
  if constexpr (std::endian::native == std::endian::little) {
    while (last - p >= 8) {
      const std::uint64_t values = digitValues(load8(p));
      const int run = leadingDigits(values);
      if (run < 8) {
        break; // the byte loop below takes the last few
      }
      mantissa = mantissa * kHundredMillion + digitsNumber(values, 8);
      p += 8;
      count += 8;
    }
  }
  while (p != last && isDigit(*p)) {
    mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
    ++p;
    ++count;
  }
  return count;
}

} // namespace

std::from_chars_result parseDoubleGeneral(const char* first, const char* last, double& value) {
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
    return std::from_chars(first, last, value);
  }
  if (p != last && (*p == 'e' || *p == 'E')) {
    const char* q = p + 1;
    const bool negativeExponent = q != last && *q == '-';
    if (q != last && (*q == '-' || *q == '+')) {
      ++q;
    }
    if (q == last || !isDigit(*q)) {
      return std::from_chars(first, last, value); // "1e", "1e+": the 'e' is not part of it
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
    return std::from_chars(first, last, value);
  }
  const auto m = static_cast<double>(mantissa);
  const double magnitude = exponent < 0 ? m / kPowersOfTen[static_cast<std::size_t>(-exponent)]
                                        : m * kPowersOfTen[static_cast<std::size_t>(exponent)];
  value = negative ? -magnitude : magnitude;
  return {p, std::errc()};
}

} // namespace emotionize
