// The floor for BVH conversion speed (issue 2, "Speed"): the least work any converter must do,
// namely read the file, find the motion numbers and write them out. It skips the hierarchy
// (everything up to the "Frame Time:" line), parses every following number with
// std::from_chars and writes them as raw 32-bit floats. No validation, no skeleton, no
// transforms: bench/run-benchmarks compares `emotionize` against this.
//
// Usage: bvh_parse_baseline INPUT.bvh OUTPUT.raw

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: bvh_parse_baseline INPUT.bvh OUTPUT.raw\n";
    return 1;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in) {
    std::cerr << argv[1] << ": cannot read\n";
    return 1;
  }
  const size_t header = text.find("Frame Time:");
  const size_t firstFrame = header == std::string::npos ? header : text.find('\n', header);
  if (firstFrame == std::string::npos) {
    std::cerr << argv[1] << ": no frame lines after a 'Frame Time:' line\n";
    return 1;
  }
  const char* p = text.data() + firstFrame;
  const char* end = text.data() + text.size();
  std::vector<float> values;
  values.reserve(text.size() / 4);
  while (p < end) {
    while (p != end && isSpace(*p)) {
      ++p;
    }
    if (p == end) {
      break;
    }
    float value = 0.0F;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc()) {
      std::cerr << argv[1] << ": not a number at byte " << (p - text.data()) << "\n";
      return 1;
    }
    values.push_back(value);
    p = next;
  }
  std::FILE* out = std::fopen(argv[2], "wb");
  if (out == nullptr ||
      std::fwrite(values.data(), sizeof(float), values.size(), out) != values.size() ||
      std::fclose(out) != 0) {
    std::cerr << argv[2] << ": cannot write\n";
    return 1;
  }
  std::cout << values.size() << " values\n";
  return 0;
}
