#pragma once
// emotionize public API: errors are values. Every function of the library that can fail returns
// a Result<T> (a value or an Error) or a Status (nothing or an Error); no exception crosses the
// library's boundary. An Error says where it happened (a file with line and column, a JSON path,
// a clip and joint) and what was expected: Error::message() is the line to show a user. The
// same types are used inside the library's modules (src/core/result.hpp), so nothing is
// converted on the way out. g++ 12 in C++20 has no std::expected, so Result is a small stand-in.
//
// Accessing value() of a failed Result (or error() of a successful one) is a precondition
// violation (asserted in debug builds).

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace emotionize {

struct Error {
  std::string where; // "walk.bvh:14:9", "walk.gltf: animations[2].samplers[0].output", "/range/A"
  std::string what;  // "expected a channel count"

  // "where: what", or just "what" when there is no location.
  [[nodiscard]] std::string message() const { return where.empty() ? what : where + ": " + what; }
};

template <class T> class [[nodiscard]] Result {
public:
  // Implicit by design, so a function returns a value or an Error as it is.
  // NOLINTNEXTLINE(google-explicit-constructor)
  Result(T value) : state_(std::move(value)) {}
  // NOLINTNEXTLINE(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}

  [[nodiscard]] bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  [[nodiscard]] const Error& error() const {
    assert(!ok());
    return std::get<1>(state_);
  }

private:
  std::variant<T, Error> state_;
};

// Result of an operation that yields nothing but may fail.
class [[nodiscard]] Status {
public:
  Status() = default;
  // NOLINTNEXTLINE(google-explicit-constructor): implicit by design, as Result's
  Status(Error error) : error_(std::move(error)), failed_(true) {}

  [[nodiscard]] bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const Error& error() const {
    assert(failed_);
    return error_;
  }

private:
  Error error_;
  bool failed_ = false;
};

} // namespace emotionize
