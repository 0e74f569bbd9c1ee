#include "io/bvh_lexer.hpp"

#include <bit>
#include <charconv>
#include <cstdint>

namespace emotionize {

namespace {

// True when the token at `at` is `before` (ends where `before` ends, at whitespace). Compares
// two 8-byte words (little-endian: the first byte is the lowest); tokens longer than 16 bytes or
// within 16 bytes of the end are not compared (they are just read). `before` lies earlier in the
// text, so its 16 bytes are readable too.
bool sameToken(const char* at, const char* end, std::string_view before) {
  constexpr size_t kWindow = 16;
  const size_t n = before.size();
  if (std::endian::native != std::endian::little || n == 0 || n > kWindow ||
      static_cast<size_t>(end - at) <= kWindow) {
    return false;
  }
  using decimal_detail::load8;
  const auto lowBytes = [](size_t bytes) { // mask of the first `bytes` (0 to 8) bytes
    return bytes >= 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * bytes)) - 1;
  };
  const std::uint64_t differ0 = (load8(at) ^ load8(before.data())) & lowBytes(n);
  const std::uint64_t differ1 =
      n <= 8 ? 0 : (load8(at + 8) ^ load8(before.data() + 8)) & lowBytes(n - 8);
  return (differ0 | differ1) == 0 && BvhLexer::isSpace(at[n]);
}

} // namespace

BvhLexer::BvhLexer(std::string_view text, std::string displayName)
    : pos_(text.data()), end_(text.data() + text.size()), lineStart_(text.data()),
      displayName_(std::move(displayName)) {}

void BvhLexer::skipWhitespace() {
  while (pos_ != end_ && isSpace(*pos_)) {
    if (*pos_ == '\n') {
      ++line_;
      lineStart_ = pos_ + 1;
    }
    ++pos_;
  }
}

const char* BvhLexer::tokenEnd(const char* from) const {
  while (from != end_ && !isSpace(*from)) {
    ++from;
  }
  return from;
}

std::string_view BvhLexer::nextToken() {
  skipWhitespace();
  const char* start = pos_;
  pos_ = tokenEnd(pos_);
  return {start, static_cast<size_t>(pos_ - start)};
}

std::string_view BvhLexer::peekToken() {
  skipWhitespace();
  return {pos_, static_cast<size_t>(tokenEnd(pos_) - pos_)};
}

std::string_view BvhLexer::restOfLine() {
  skipLineSpace();
  const char* start = pos_;
  while (pos_ != end_ && *pos_ != '\n') {
    ++pos_;
  }
  const char* last = pos_;
  while (last != start && isSpace(*(last - 1))) {
    --last;
  }
  return {start, static_cast<size_t>(last - start)};
}

Error BvhLexer::numberError() const {
  const std::string_view token(pos_, static_cast<size_t>(tokenEnd(pos_) - pos_));
  // parseDouble gives std::from_chars's answer; the error path asks std::from_chars directly.
  const char* digits = (pos_ != end_ && *pos_ == '+') ? pos_ + 1 : pos_;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(digits, end_, value);
  const bool whole = ptr == end_ || isSpace(*ptr);
  if (!whole || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    return errorAt(pos_, "expected a number, found " + describeToken(token));
  }
  return errorAt(pos_, "expected a finite number, found " + describeToken(token));
}

Result<BvhLexer::LineNumbers> BvhLexer::lineNumbers(size_t count) {
  if (lineValues_.size() != count) {
    lineValues_.assign(count, 0.0);
    lineTokens_.assign(count, {});
  }
  // A local cursor, kept in a register (pos_ is written back once per line).
  LineNumbers line;
  const char* at = pos_;
  while (at != end_ && *at != '\n') {
    if (line.found < count) {
      std::string_view& token = lineTokens_[line.found];
      const char* end =
          sameToken(at, end_, token) ? at + token.size() : numberEnd(at, lineValues_[line.found]);
      if (end == nullptr) {
        pos_ = at;
        return numberError();
      }
      token = {at, static_cast<size_t>(end - at)};
      at = end;
    } else {
      if (line.first_extra == nullptr) {
        line.first_extra = at;
      }
      at = tokenEnd(at);
    }
    ++line.found;
    at = lineSpaceEnd(at);
  }
  pos_ = at;
  line.values = lineValues_;
  return line;
}

bool BvhLexer::integer(long long& value) {
  skipWhitespace();
  const char* after = tokenEnd(pos_);
  const auto [ptr, ec] = std::from_chars(pos_, after, value);
  if (ptr != after || ec != std::errc() || after == pos_ || *pos_ == '-') {
    return false;
  }
  pos_ = after;
  return true;
}

std::string BvhLexer::whereAt(const char* at) const {
  const long column = (at >= lineStart_ ? at - lineStart_ : 0) + 1;
  return displayName_ + ":" + std::to_string(line_) + ":" + std::to_string(column);
}

std::string describeToken(std::string_view token) {
  if (token.empty()) {
    return "end of file";
  }
  constexpr size_t kMaxShown = 40;
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string.
  std::string shown = "'";
  shown += token.substr(0, kMaxShown);
  shown += token.size() > kMaxShown ? "...'" : "'";
  return shown;
}

} // namespace emotionize
