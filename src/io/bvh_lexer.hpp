#pragma once
// A cursor over BVH text that hands out whitespace-separated tokens and numbers without
// allocating, and knows the line and column of every position it has passed.
//
// Whitespace is space, tab, CR and LF, so CRLF files read like LF files. Lines are counted at
// LF; columns are 1-based byte offsets within the line (a tab counts as one column). Numbers
// are read with std::from_chars (one pass, no locale): an optional '+' or '-', digits with an
// optional fraction and exponent (".0333", "-1.2e-05"); the number must end at whitespace or
// at the end of the text.

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>

#include "core/result.hpp"

namespace emotionize {

class BvhLexer {
public:
  BvhLexer(std::string_view text, std::string displayName);

  [[nodiscard]] bool atEnd() const { return pos_ == end_; }
  // Skips spaces, tabs and line ends.
  void skipWhitespace();
  // Skips spaces, tabs and CR, stopping at LF: frame lines are one frame each.
  void skipLineSpace();
  // True when the cursor stands on LF (or at the end): the current line has no more tokens.
  [[nodiscard]] bool atLineEnd() const { return pos_ == end_ || *pos_ == '\n'; }

  // The next token (after skipping whitespace); empty at the end of the text.
  std::string_view nextToken();
  // The next token without consuming it.
  [[nodiscard]] std::string_view peekToken();
  // The rest of the current line after skipping spaces and tabs, without trailing whitespace
  // (joint names may contain spaces: "Bip01 L Thigh").
  std::string_view restOfLine();

  // Reads a finite number at the cursor (no whitespace is skipped). On failure the cursor does
  // not move and the error points at the offending token. Inline: it runs once per value.
  Result<double> number() {
    const char* start = pos_;
    const char* digits = (pos_ != end_ && *pos_ == '+') ? pos_ + 1 : pos_;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits, end_, value);
    const bool whole = ptr == end_ || isSpace(*ptr); // the number is the whole token
    if (ec == std::errc() && whole && std::abs(value) <= kFloatLimit) {
      pos_ = ptr;
      return value;
    }
    return numberError(start, whole, ec);
  }
  // Reads a non-negative integer token after skipping whitespace, into `value`; false when the
  // token is not one (the cursor then stands on the token's start).
  bool integer(long long& value);
  // Moves past the token at the cursor without reading it.
  void skipToken();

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
  [[nodiscard]] Error numberError(const char* start, bool whole, std::errc ec) const;

  const char* pos_;
  const char* end_;
  const char* lineStart_;
  int line_ = 1;
  std::string displayName_;
};

// "'token'" for messages, or "end of file" for an empty token; long tokens are cut.
[[nodiscard]] std::string describeToken(std::string_view token);

} // namespace emotionize
