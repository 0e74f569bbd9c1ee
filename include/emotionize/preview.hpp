#pragma once
// emotionize public API: a conversion's preview drawn again from its report (the command
// line's `emotionize preview REPORT.json`): the filmstrip picture (PNG) and the player page
// (HTML, three.js inline), from the report, the input it names and the variants beside it,
// without converting. The files are returned as bytes with the paths they belong at, beside
// the report ("walk.report.json" -> "walk.preview.png", "walk.preview.html").

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <emotionize/result.hpp>

namespace emotionize::api {

namespace detail {
struct Access;
} // namespace detail

struct PreviewOptions {
  std::filesystem::path input;     // empty = the report's input.path (from the working folder or
                                   // the report's)
  std::string clip;                // the animation to preview; empty = the first
  std::optional<double> bvh_scale; // BVH units to metres, as the conversion had them
};

// What a report names, read back. Immutable; safe to share between threads.
class PreviewSource {
public:
  struct Impl; // opaque: defined inside the library

private:
  PreviewSource() = default; // made by the library only
  std::shared_ptr<const Impl> impl_;
  friend struct detail::Access;
};

struct PreviewFile {
  std::filesystem::path path;
  std::vector<unsigned char> bytes;
};

struct PreviewFiles {
  std::vector<PreviewFile> files; // the picture, then the page unless refused
  // Set when the page would embed more than 64 MiB of glTF and is not made (the picture is).
  std::optional<Error> refused;
};

// Errors: the report, the input or an output it names cannot be read or does not match.
[[nodiscard]] Result<PreviewSource> readPreviewSource(const std::filesystem::path& report,
                                                      const PreviewOptions& options = {});

// Errors: drawing or encoding failed.
[[nodiscard]] Result<PreviewFiles> encodePreview(const PreviewSource& source,
                                                 const std::filesystem::path& report);

} // namespace emotionize::api
