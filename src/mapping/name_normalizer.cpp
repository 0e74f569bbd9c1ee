#include "mapping/name_normalizer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace emotionize {
namespace {

bool isUpper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool isLower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}
bool isAlnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}

// Words of a name, lower-cased. A word ends at a separator, before an upper-case letter that
// follows a lower-case one ("upperArm"), before the last capital of a run followed by a
// lower-case letter ("LHip" -> L Hip), and where letters and digits meet ("Spine1").
std::vector<std::string> splitWords(std::string_view name) {
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!isAlnum(c)) {
      flush();
      continue;
    }
    if (!word.empty()) {
      const char prev = name[i - 1];
      const bool next_lower = i + 1 < name.size() && isLower(name[i + 1]);
      const bool camel = isUpper(c) && (isLower(prev) || (isUpper(prev) && next_lower));
      const bool digit_edge = isDigit(c) != isDigit(prev);
      if (camel || digit_edge) {
        flush();
      }
    }
    word.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  flush();
  return words;
}

bool isNumber(const std::string& word) {
  return !word.empty() && std::all_of(word.begin(), word.end(), isDigit);
}

// Leading words that name a rig or tool, not a body part.
constexpr std::array<std::string_view, 9> kPrefixWords{"mixamorig", "bip", "j",  "def", "org",
                                                       "b",         "c",   "cc", "base"};

std::string_view stripDecorations(std::string_view name) {
  // glTF readers make duplicate node names unique with "#<index>".
  if (const size_t hash = name.rfind('#');
      hash != std::string_view::npos && hash + 1 < name.size() &&
      std::all_of(name.begin() + static_cast<long>(hash) + 1, name.end(), isDigit)) {
    name = name.substr(0, hash);
  }
  if (const size_t colon = name.find_last_of(":|"); colon != std::string_view::npos) {
    name = name.substr(colon + 1);
  }
  return name;
}

} // namespace

NormalizedName normalizeJointName(std::string_view name) {
  std::vector<std::string> words = splitWords(stripDecorations(name));
  NormalizedName out;
  // Rig prefixes only count at the start ("b_Hip", "Bip01 Pelvis", "J_Bip_C_Hips").
  size_t first = 0;
  while (first < words.size() &&
         (isNumber(words[first]) || std::find(kPrefixWords.begin(), kPrefixWords.end(),
                                              words[first]) != kPrefixWords.end())) {
    ++first;
  }
  bool left = false;
  bool right = false;
  std::vector<std::string> body;
  for (size_t i = first; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (word == "l" || word == "left") {
      left = true;
    } else if (word == "r" || word == "right") {
      right = true;
    } else if (!isNumber(word)) {
      body.push_back(word);
    }
  }
  if (!body.empty() && (body.back() == "end" || body.back() == "nub")) {
    out.end_marker = true;
  }
  for (const std::string& word : body) {
    out.core += word;
  }
  // All-lower-case names glue the side on: "leftarm".
  for (const auto& [prefix, isLeft] : {std::pair<std::string_view, bool>{"left", true},
                                       std::pair<std::string_view, bool>{"right", false}}) {
    if (out.core.size() > prefix.size() && out.core.starts_with(prefix)) {
      out.core.erase(0, prefix.size());
      (isLeft ? left : right) = true;
    }
  }
  out.side_clash = left && right;
  out.side = left == right ? Side::center : (left ? Side::left : Side::right);
  return out;
}

} // namespace emotionize
