#include "io/fbx_container.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>
#include <string_view>

namespace emotionize {
namespace {

constexpr std::string_view kMagic{"Kaydara FBX Binary  \0\x1a\0", 23};
constexpr std::uint32_t kOldestVersion = 7000;
constexpr std::uint32_t kNewestVersion = 7700;
constexpr int kMaxDepth = 64;

std::string versionText(std::uint32_t version) {
  return std::to_string(version) + " (FBX " + std::to_string(version / 1000) + "." +
         std::to_string(version / 100 % 10) + ")";
}

Status checkVersion(std::uint32_t version, const std::string& file) {
  if (version < kOldestVersion) {
    return Error{file, "FBX version " + versionText(version) +
                           " is not supported; FBX 7.0 to 7.7 files are (re-export as FBX 7.x)"};
  }
  if (version > kNewestVersion) {
    return Error{file, "FBX version " + versionText(version) +
                           " is newer than the FBX 7.0 to 7.7 files that are supported"};
  }
  return {};
}

class BinaryChecker {
public:
  BinaryChecker(std::span<const unsigned char> bytes, std::uint32_t version, std::string file)
      : bytes_(bytes), wide_(version >= 7500), file_(std::move(file)) {}

  // The record list starting at `pos`, ending at `end` (nested) or at the top-level null record.
  Status checkList(std::uint64_t pos, std::uint64_t end, bool topLevel, int depth) {
    if (depth > kMaxDepth) {
      return fail(pos, "nodes are nested more than " + std::to_string(kMaxDepth) + " deep");
    }
    while (true) {
      if (!topLevel && pos == end) {
        return fail(pos, "a nested node list ends without its null record");
      }
      if (pos + headerSize() > end) {
        return fail(pos, topLevel ? "the file ends before the null record that closes its node "
                                    "list (truncated?)"
                                  : "a node header runs past the end of its parent node");
      }
      const std::uint64_t recordEnd = read(pos);
      const std::uint64_t properties = read(pos + fieldSize());
      const std::uint64_t propertyBytes = read(pos + 2 * fieldSize());
      const unsigned nameLength = bytes_[pos + 3 * fieldSize()];
      if (recordEnd == 0 && properties == 0 && propertyBytes == 0 && nameLength == 0) {
        const std::uint64_t after = pos + headerSize();
        if (!topLevel && after != end) {
          return fail(pos, "a null record ends a nested node list before its parent node ends");
        }
        return {};
      }
      const std::uint64_t nameStart = pos + headerSize();
      if (nameStart + nameLength > end) {
        return fail(pos, "a node name runs past the end of " +
                             std::string(topLevel ? "the file (truncated?)" : "its parent node"));
      }
      const std::string name(reinterpret_cast<const char*>(bytes_.data() + nameStart), nameLength);
      const std::string node = "node '" + name + "'";
      const std::uint64_t propertyStart = nameStart + nameLength;
      if (recordEnd > bytes_.size()) {
        return fail(pos, node + " claims to end at byte " + std::to_string(recordEnd) +
                             ", past the end of the file (" + std::to_string(bytes_.size()) +
                             " bytes; truncated?)");
      }
      if (recordEnd > end || recordEnd < propertyStart ||
          propertyBytes > recordEnd - propertyStart) {
        return fail(pos, node + " claims to end at byte " + std::to_string(recordEnd) + " with " +
                             std::to_string(propertyBytes) +
                             " bytes of properties, which does not fit between byte " +
                             std::to_string(propertyStart) + " and byte " + std::to_string(end));
      }
      if (properties > propertyBytes) {
        return fail(pos, node + " claims " + std::to_string(properties) + " properties in " +
                             std::to_string(propertyBytes) + " bytes");
      }
      if (Status s =
              checkProperties(propertyStart, propertyStart + propertyBytes, properties, node);
          !s) {
        return s;
      }
      const std::uint64_t childStart = propertyStart + propertyBytes;
      if (childStart < recordEnd) {
        if (Status s = checkList(childStart, recordEnd, false, depth + 1); !s) {
          return s;
        }
      }
      pos = recordEnd;
    }
  }

private:
  [[nodiscard]] std::uint64_t fieldSize() const { return wide_ ? 8 : 4; }
  [[nodiscard]] std::uint64_t headerSize() const { return 3 * fieldSize() + 1; }
  [[nodiscard]] std::uint64_t read(std::uint64_t pos) const {
    std::uint64_t value = 0;
    std::memcpy(&value, bytes_.data() + pos, fieldSize()); // little-endian hosts only
    return value;
  }
  [[nodiscard]] std::uint32_t read32(std::uint64_t pos) const {
    std::uint32_t value = 0;
    std::memcpy(&value, bytes_.data() + pos, 4);
    return value;
  }

  Status checkProperties(std::uint64_t pos, std::uint64_t end, std::uint64_t count,
                         const std::string& node) {
    for (std::uint64_t p = 0; p < count; ++p) {
      const std::string property = node + " property " + std::to_string(p);
      if (pos >= end) {
        return fail(pos, property + " lies past the node's property bytes");
      }
      const char type = static_cast<char>(bytes_[pos]);
      std::uint64_t size = 0;
      switch (type) {
      case 'C': size = 1; break;
      case 'Y': size = 2; break;
      case 'I':
      case 'F': size = 4; break;
      case 'D':
      case 'L': size = 8; break;
      case 'S':
      case 'R':
        if (end - pos - 1 < 4) {
          return fail(pos, property + ": its length runs past the node's property bytes");
        }
        size = 4 + std::uint64_t{read32(pos + 1)};
        break;
      case 'f':
      case 'i':
      case 'd':
      case 'l':
      case 'b': {
        if (end - pos - 1 < 12) {
          return fail(pos, property + ": its array header runs past the node's property bytes");
        }
        const std::uint64_t length = read32(pos + 1);
        const std::uint32_t encoding = read32(pos + 5);
        const std::uint64_t stored = read32(pos + 9);
        const std::uint64_t element = type == 'b' ? 1 : (type == 'f' || type == 'i') ? 4 : 8;
        if (encoding > 1) {
          return fail(pos, property + " has array encoding " + std::to_string(encoding) +
                               ", expected 0 (raw) or 1 (deflate)");
        }
        if (encoding == 0 && stored != length * element) {
          return fail(pos, property + " holds " + std::to_string(length) + " raw elements in " +
                               std::to_string(stored) + " bytes, expected " +
                               std::to_string(length * element));
        }
        size = 12 + stored;
        break;
      }
      default:
        return fail(pos, property + " has the unknown type code " +
                             std::to_string(static_cast<unsigned char>(type)));
      }
      if (size > end - pos - 1) {
        return fail(pos, property + " (" + std::string(1, type) + ", " + std::to_string(size) +
                             " bytes) runs past the node's property bytes");
      }
      pos += 1 + size;
    }
    if (pos != end) {
      return fail(pos,
                  node + " has " + std::to_string(end - pos) + " bytes after its last property");
    }
    return {};
  }

  Status fail(std::uint64_t pos, const std::string& what) const {
    return Error{file_ + ": byte " + std::to_string(pos), what};
  }

  std::span<const unsigned char> bytes_;
  bool wide_;
  std::string file_;
};

// ASCII FBX: "FBXVersion: 7400" in the header (within the first 64 KiB).
Result<FbxContainer> checkAscii(std::span<const unsigned char> bytes, const std::string& file) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                              std::min<std::size_t>(bytes.size(), 65536));
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool looksLikeText =
      first != std::string_view::npos &&
      (text[first] == ';' || std::isalpha(static_cast<unsigned char>(text[first])) != 0) &&
      std::none_of(text.begin(), text.end(), [](char c) { return c == '\0'; });
  if (!looksLikeText) {
    return Error{file, "not an FBX file: expected the binary FBX header \"Kaydara FBX Binary\" "
                       "or ASCII FBX text"};
  }
  constexpr std::string_view kKey = "FBXVersion:";
  const std::size_t at = text.find(kKey);
  if (at == std::string_view::npos) {
    return Error{file, "ASCII FBX without an FBXVersion in its FBXHeaderExtension"};
  }
  std::size_t digits = text.find_first_not_of(" \t", at + kKey.size());
  std::uint32_t version = 0;
  int count = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits])) != 0 &&
         count < 6) {
    version = version * 10 + static_cast<std::uint32_t>(text[digits] - '0');
    ++digits;
    ++count;
  }
  if (count == 0) {
    return Error{file, "ASCII FBX whose FBXVersion is not a number"};
  }
  if (Status s = checkVersion(version, file); !s) {
    return s.error();
  }
  return FbxContainer{false, version};
}

} // namespace

Result<FbxContainer> checkFbxContainer(std::span<const unsigned char> bytes,
                                       const std::string& file) {
  constexpr std::string_view kKaydara = "Kaydara";
  const std::string_view start(reinterpret_cast<const char*>(bytes.data()),
                               std::min(bytes.size(), kMagic.size()));
  if (start.substr(0, kKaydara.size()) != kKaydara) {
    return checkAscii(bytes, file);
  }
  if (bytes.size() < kMagic.size() + 4 || start != kMagic) {
    return Error{file + ": byte 0",
                 "expected the binary FBX header \"Kaydara FBX Binary  \\0\\x1a\\0\" and a "
                 "version (27 bytes)"};
  }
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + kMagic.size(), 4);
  if (Status s = checkVersion(version, file); !s) {
    return s.error();
  }
  BinaryChecker checker(bytes, version, file);
  if (Status s = checker.checkList(kMagic.size() + 4, bytes.size(), true, 0); !s) {
    return s.error();
  }
  return FbxContainer{true, version};
}

} // namespace emotionize
