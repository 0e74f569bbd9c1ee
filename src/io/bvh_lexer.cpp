#include "io/bvh_lexer.hpp"

#include <charconv>

namespace emotionize {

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

void BvhLexer::skipLineSpace() {
  while (pos_ != end_ && (*pos_ == ' ' || *pos_ == '\t' || *pos_ == '\r')) {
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

Error BvhLexer::numberError(const char* start, bool whole, std::errc ec) const {
  const std::string_view token(start, static_cast<size_t>(tokenEnd(start) - start));
  if (!whole || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    return errorAt(start, "expected a number, found " + describeToken(token));
  }
  return errorAt(start, "expected a finite number, found " + describeToken(token));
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

void BvhLexer::skipToken() {
  pos_ = tokenEnd(pos_);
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
  if (token.size() > kMaxShown) {
    return "'" + std::string(token.substr(0, kMaxShown)) + "...'";
  }
  return "'" + std::string(token) + "'";
}

} // namespace emotionize
