#pragma once
// A cursor over BVH text that hands out whitespace-separated tokens and numbers without
// allocating, and knows the line and column of every position it has passed.
//
// Whitespace is space, tab, CR and LF, so CRLF files read like LF files. Lines are counted at
// LF; columns are 1-based byte offsets within the line (a tab counts as one column). Numbers
// are read exactly as std::from_chars reads them (one pass, no locale; io/decimal_number.hpp
// is a faster equivalent): an optional '+' or '-', digits with an optional fraction and exponent
// (".0333", "-1.2e-05"); the number must end at whitespace or at the end of the text.

#include <charconv>
#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/result.hpp"
#include "io/decimal_number.hpp"

namespace emotionize {

class BvhLexer {
public:
  BvhLexer(std::string_view text, std::string displayName);

  [[nodiscard]] bool atEnd() const { return pos_ == end_; }
  // Skips spaces, tabs and line ends.
  void skipWhitespace();
  // Skips spaces, tabs and CR, stopping at LF: frame lines are one frame each.
  void skipLineSpace() { pos_ = lineSpaceEnd(pos_); }

  // The next token (after skipping whitespace); empty at the end of the text.
  std::string_view nextToken();
  // The next token without consuming it.
  [[nodiscard]] std::string_view peekToken();
  // The rest of the current line after skipping spaces and tabs, without trailing whitespace
  // (joint names may contain spaces: "Bip01 L Thigh").
  std::string_view restOfLine();

  // Reads a finite number at the cursor (no whitespace is skipped). On failure the cursor does
  // not move and the error points at the offending token.
  Result<double> number() {
    double value = 0.0;
    if (const char* end = numberEnd(pos_, value)) {
      pos_ = end;
      return value;
    }
    return numberError();
  }
  // The numbers of the current line (a frame line), up to its LF: the first `count` are read as
  // number() reads them, any further tokens are only counted. On success the cursor stands at
  // the line end. A token spelled exactly as the same token of the previous frame line keeps
  // that line's value unparsed (motion files repeat many values: fingers, unused axes).
  struct LineNumbers {
    size_t found = 0;                  // tokens on the line
    const char* first_extra = nullptr; // the token after the first `count`, if any
    std::span<const double> values;    // `count` values, valid up to `found`
  };
  Result<LineNumbers> lineNumbers(size_t count);
  // Reads a non-negative integer token after skipping whitespace, into `value`; false when the
  // token is not one (the cursor then stands on the token's start).
  bool integer(long long& value);

  // "name:line:column" of the cursor, or of `at` when it lies on the current line.
  [[nodiscard]] std::string where() const { return whereAt(pos_); }
  [[nodiscard]] std::string whereAt(const char* at) const;
  [[nodiscard]] Error error(const std::string& what) const { return Error{where(), what}; }
  [[nodiscard]] Error errorAt(const char* at, const std::string& what) const {
    return Error{whereAt(at), what};
  }
  // Bytes left from the cursor to the end of the text.
  [[nodiscard]] size_t remaining() const { return static_cast<size_t>(end_ - pos_); }
  [[nodiscard]] const char* position() const { return pos_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& displayName() const { return displayName_; }

  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  // Largest magnitude that still converts to a finite float.
  static constexpr double kFloatLimit = 3.4e38;

private:
  [[nodiscard]] const char* tokenEnd(const char* from) const;
  // The end of the spaces, tabs and CR at `from`. Inline, like numberEnd: they run once per
  // value.
  [[nodiscard]] const char* lineSpaceEnd(const char* from) const {
    while (from != end_ && (*from == ' ' || *from == '\t' || *from == '\r')) {
      ++from;
    }
    return from;
  }
  // Reads the finite number at `from` (up to whitespace or the end) into `value` and returns
  // its end, or nullptr when the token there is no finite number.
  [[nodiscard]] const char* numberEnd(const char* from, double& value) const {
    const char* digits = (from != end_ && *from == '+') ? from + 1 : from;
    const auto [ptr, ec] = parseDouble(digits, end_, value);
    if (ec == std::errc() && (ptr == end_ || isSpace(*ptr)) && std::abs(value) <= kFloatLimit) {
      return ptr;
    }
    return nullptr;
  }
  // Why the token at the cursor is no finite number.
  [[nodiscard]] Error numberError() const;

  const char* pos_;
  const char* end_;
  const char* lineStart_;
  int line_ = 1;
  std::string displayName_;
  std::vector<double> lineValues_;           // the last frame line's values
  std::vector<std::string_view> lineTokens_; // and their tokens
};

// "'token'" for messages, or "end of file" for an empty token; long tokens are cut.
[[nodiscard]] std::string describeToken(std::string_view token);

} // namespace emotionize
