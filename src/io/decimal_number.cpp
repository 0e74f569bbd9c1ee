#include "io/decimal_number.hpp"

namespace emotionize {

std::from_chars_result parseDoubleFallback(const char* first, const char* last, double& value) {
  return std::from_chars(first, last, value);
}

} // namespace emotionize
