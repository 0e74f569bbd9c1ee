// emotionize-profile-reference: prints emotions/REFERENCE.md (every key of an emotion profile)
// as generated from the profile schema.

#include <iostream>

#include "emotion/reference.hpp"

int main() {
  std::cout << emotionize::profileReferenceMarkdown();
  return std::cout.good() ? 0 : 1;
}
