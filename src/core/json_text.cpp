#include "core/json_text.hpp"

#include <optional>
#include <vector>

namespace emotionize {
namespace {

using nlohmann::json;

// The position of the first bracket past kMaxJsonDepth, if any (strings are skipped).
std::optional<std::size_t> tooDeep(std::string_view text) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return i;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

std::string lineColumn(std::string_view text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (const char c : key) {
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  }
  return out;
}

// nlohmann's "[json.exception.parse_error.101] parse error at ..." without the bracket.
std::string readable(const std::string& what) {
  const std::size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// Builds the document like nlohmann's own DOM parser, and refuses duplicate keys.
class StrictBuilder {
public:
  explicit StrictBuilder(json& root) : root_(root) {}

  bool null() { return add(nullptr); }
  bool boolean(bool value) { return add(value); }
  bool number_integer(json::number_integer_t value) { return add(value); }
  bool number_unsigned(json::number_unsigned_t value) { return add(value); }
  bool number_float(json::number_float_t value, const json::string_t& /*text*/) {
    return add(value);
  }
  bool string(json::string_t& value) { return add(std::move(value)); }
  bool binary(json::binary_t& value) { return add(json::binary(std::move(value))); }
  bool start_object(std::size_t /*size*/) { return open(json::object()); }
  bool start_array(std::size_t /*size*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& key) {
    if (stack_.back().value->contains(key)) {
      std::string pointer;
      for (std::size_t i = 0; i + 1 < stack_.size(); ++i) { // the containers around this object
        const Level& level = stack_[i];
        pointer += "/" + (level.value->is_array() ? std::to_string(level.value->size() - 1)
                                                  : escapePointerToken(*level.key));
      }
      error_ = "duplicate key " + pointer + "/" + escapePointerToken(key);
      return false;
    }
    stack_.back().key = std::move(key);
    return true;
  }
  bool parse_error(std::size_t /*position*/, const std::string& /*token*/,
                   const nlohmann::detail::exception& e) {
    error_ = readable(e.what());
    return false;
  }

  [[nodiscard]] const std::string& error() const { return error_; }

private:
  struct Level {
    json* value;
    std::optional<std::string> key; // the object key being read; array levels have none
  };

  // Places a value where the parse stands and returns it.
  json* place(json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Level& level = stack_.back();
    if (level.value->is_array()) {
      level.value->push_back(std::move(value));
      return &level.value->back();
    }
    json& slot = (*level.value)[*level.key];
    slot = std::move(value);
    return &slot;
  }
  bool add(json value) {
    place(std::move(value));
    return true;
  }
  bool open(json container) {
    json* placed = place(std::move(container));
    stack_.push_back({placed, std::nullopt});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  json& root_;
  std::vector<Level> stack_;
  std::string error_;
};

} // namespace

Result<json> parseJson(std::string_view text, const std::string& where) {
  if (const std::optional<std::size_t> at = tooDeep(text)) {
    return Error{where, "invalid JSON: nesting deeper than " + std::to_string(kMaxJsonDepth) +
                            " levels at " + lineColumn(text, *at)};
  }
  json document;
  StrictBuilder builder(document);
  bool parsed = false;
  try { // the parser reports through the builder; only allocation failures throw
    parsed = json::sax_parse(text.begin(), text.end(), &builder);
  } catch (const std::exception& e) {
    return Error{where, std::string("invalid JSON: ") + e.what()};
  }
  if (!parsed) {
    return Error{where, "invalid JSON: " + builder.error()};
  }
  return document;
}

Result<std::string> dumpJson(const nlohmann::ordered_json& json, int indent,
                             const std::string& where) {
  try {
    return json.dump(indent);
  } catch (const nlohmann::json::type_error& e) { // 316: invalid UTF-8 byte
    return Error{where, "cannot write as JSON, a name is not UTF-8 text: " + readable(e.what())};
  }
}

} // namespace emotionize
