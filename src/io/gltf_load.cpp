#include "io/gltf_load.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <exception>
#include <optional>
#include <span>
#include <string_view>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "core/bounded_file.hpp"
#include "core/json_text.hpp"
#include "io/glb_container.hpp"
#include "io/gltf_json_rules.hpp"
#include "io/gltf_validate.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;

// The folder tinygltf may read from (canonical).
struct Fence {
  fs::path folder;
  std::vector<fs::path>* read; // every file read through the fence
};

bool inside(const Fence& fence, const std::string& file) {
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(file, error), error);
  if (error) {
    return false;
  }
  const fs::path relative = resolved.lexically_relative(fence.folder);
  return !relative.empty() && *relative.begin() != "..";
}

// No `~` or `$VAR` expansion: a URI names a file relative to the input.
std::string keepFilePath(const std::string& file, void* /*user*/) {
  return file;
}

// Existence is not fenced, reading is: a file found outside the folder (tinygltf also tries the
// working directory) then fails with a message that says why.
bool fencedReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& file,
                         void* user) {
  if (static_cast<const Fence*>(user)->folder.empty()) {
    *err = "a glTF held in memory has no folder to read files from (use data: URIs or a .glb)";
    return false;
  }
  if (!inside(*static_cast<const Fence*>(user), file)) {
    *err = "outside the input's folder";
    return false;
  }
  Result<FileBytes> bytes = readBoundedFile(file, kMaxMotionFileBytes, "a glTF buffer or image");
  if (!bytes) {
    *err = bytes.error().message();
    return false;
  }
  out->assign(bytes->bytes().begin(), bytes->bytes().end());
  static_cast<const Fence*>(user)->read->emplace_back(file);
  return true;
}

// Existence by stat, without opening: tinygltf's own check opens the file, which blocks on a
// FIFO. Reading (above) then says what the file is. A document held in memory has no files:
// every one "exists", so the read says why it is refused.
bool fileExistsWithoutOpening(const std::string& file, void* user) {
  if (static_cast<const Fence*>(user)->folder.empty()) {
    return true;
  }
  struct stat info {};
  return ::stat(file.c_str(), &info) == 0;
}

// Keeps the encoded image bytes for the writer instead of decoding them. tinygltf hands over an
// image's bufferView bytes without checking that the view fits its buffer (`user` is the model
// being loaded, whose buffers and views are already parsed), so that is checked here first.
bool keepImageEncoded(tinygltf::Image* image, const int index, std::string* err,
                      std::string* /*warn*/, int /*width*/, int /*height*/,
                      const unsigned char* bytes, int size, void* user) {
  if (image->bufferView >= 0) {
    const auto& model = *static_cast<const tinygltf::Model*>(user);
    const tinygltf::BufferView& view = model.bufferViews[image->bufferView];
    const std::size_t bufferSize = model.buffers[view.buffer].data.size();
    if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset) {
      *err += "images[" + std::to_string(index) + "]: buffer view " +
              std::to_string(image->bufferView) + " lies past the end of buffer " +
              std::to_string(view.buffer) + "\n";
      return false;
    }
  }
  if (size > 0) {
    image->image.assign(bytes, bytes + size);
  }
  image->as_is = true;
  return true;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

// URIs are percent-encoded; tinygltf decodes them before opening the file.
std::string percentDecode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      const int high = hexDigit(uri[i + 1]);
      const int low = hexDigit(uri[i + 2]);
      if (high >= 0 && low >= 0) {
        out += static_cast<char>(high * 16 + low);
        i += 2;
        continue;
      }
    }
    out += uri[i];
  }
  return out;
}

bool hasScheme(const std::string& uri) {
  const std::size_t colon = uri.find(':');
  if (colon == std::string::npos || colon == 0) {
    return false;
  }
  for (std::size_t i = 0; i < colon; ++i) {
    const auto c = static_cast<unsigned char>(uri[i]);
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') {
      return false;
    }
  }
  return true;
}

bool leavesFolder(const std::string& uri) {
  const std::string decoded = percentDecode(uri);
  if (decoded.empty() || decoded.front() == '/' || decoded.front() == '\\' || hasScheme(decoded)) {
    return true;
  }
  const fs::path normal = fs::path(decoded).lexically_normal();
  return !normal.empty() && *normal.begin() == "..";
}

// The first buffers[i].uri / images[i].uri that leaves the input's folder.
std::optional<Error> checkUris(const nlohmann::json& document, const std::string& file) {
  for (const char* array : {"buffers", "images"}) {
    const auto it = document.find(array);
    if (it == document.end() || !it->is_array()) {
      continue;
    }
    for (std::size_t i = 0; i < it->size(); ++i) {
      const nlohmann::json& item = (*it)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) {
        continue;
      }
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) != 0 && leavesFolder(uri)) {
        return gltfError(file, std::string(array) + "[" + std::to_string(i) + "].uri",
                         "'" + uri + "' points outside the input's folder");
      }
    }
  }
  return std::nullopt;
}

bool hasGlbMagic(std::span<const unsigned char> bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

bool hasGlbExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".glb";
}

// tinygltf's multi-line message as one line.
std::string oneLine(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "; ";
    } else {
      out += c;
    }
  }
  while (out.size() >= 2 && out.compare(out.size() - 2, 2, "; ") == 0) {
    out.resize(out.size() - 2);
  }
  return out;
}

// The JSON text through the one strict JSON entry (depth, duplicate keys) and the glTF rules
// tinygltf would not check, before tinygltf parses it.
std::optional<Error> precheck(std::span<const unsigned char> bytes, bool binary,
                              const std::string& file) {
  std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (binary) {
    Result<GlbChunks> chunks = splitGlb(bytes, file);
    if (!chunks) {
      return chunks.error();
    }
    text = chunks->json;
  }
  Result<nlohmann::json> document = parseJson(text, file);
  if (!document) {
    return document.error();
  }
  if (!document->is_object()) {
    return Error{file, "invalid glTF: the top level is not a JSON object"};
  }
  if (std::optional<Error> problem = checkGltfJson(*document, file)) {
    return problem;
  }
  return checkUris(*document, file);
}

// `folder` is the canonical folder external files may come from; empty for a document held in
// memory, which may not name any.
Result<GltfDocument> parseDocument(std::span<const unsigned char> bytes, const std::string& file,
                                   bool glbExtension, const fs::path& folder) {
  // The container is what the bytes say; the extension only has to agree for .glb.
  const bool binary = hasGlbMagic(bytes);
  if (!binary && glbExtension) {
    return Error{file, "not a binary glTF file: expected 'glTF' in its first 4 bytes"};
  }
  if (std::optional<Error> problem = precheck(bytes, binary, file)) {
    return *problem;
  }

  GltfDocument document;
  Fence fence{folder, &document.external_files};
  document.binary = binary;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageEncoded, &document.model);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{fileExistsWithoutOpening, keepFilePath,
                                              fencedReadWholeFile, tinygltf::WriteWholeFile,
                                              &fence});
  std::string err;
  std::string warn;
  const auto length = static_cast<unsigned int>(bytes.size());
  const std::string baseDir = fence.folder.string();
  bool loaded = false;
  try { // tinygltf reports through err, but its JSON library and allocations may still throw
    loaded = binary ? loader.LoadBinaryFromMemory(&document.model, &err, &warn, bytes.data(),
                                                  length, baseDir)
                    : loader.LoadASCIIFromString(&document.model, &err, &warn,
                                                 reinterpret_cast<const char*>(bytes.data()),
                                                 length, baseDir);
  } catch (const std::exception& e) {
    return Error{file, std::string("tinygltf: ") + e.what()};
  }
  if (!loaded || !err.empty()) {
    std::string what = oneLine(err.empty() ? warn : err);
    return Error{file, what.empty() ? "tinygltf could not parse the file" : "tinygltf: " + what};
  }
  if (!warn.empty()) {
    document.warnings.push_back("tinygltf: " + oneLine(warn));
  }
  return document;
}

} // namespace

Result<GltfDocument> loadGltfDocument(const fs::path& path) {
  const std::string file = path.filename().string();
  Result<FileBytes> read = readBoundedFile(path, kMaxMotionFileBytes, "a glTF file");
  if (!read) {
    return read.error();
  }
  std::error_code error;
  const fs::path folder = fs::weakly_canonical(fs::absolute(path, error).parent_path(), error);
  if (error) {
    return Error{path.string(), "cannot resolve the file's folder: " + error.message()};
  }
  return parseDocument(read->bytes(), file, hasGlbExtension(path), folder);
}

Result<GltfDocument> parseGltfDocument(std::span<const unsigned char> bytes,
                                       const std::string& name) {
  return parseDocument(bytes, name, hasGlbExtension(name), {});
}

} // namespace emotionize
