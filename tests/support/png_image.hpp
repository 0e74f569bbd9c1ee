#pragma once
// A decoded PNG for tests of the preview picture: read back with Cairo (the library that drew
// it), with the pixel questions the tests ask: is anything drawn in a rectangle, and do two
// rectangles of the same size (in one image or in two) hold the same pixels.

#include <cairo.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "preview/filmstrip_layout.hpp"

namespace emotionize::test {

class PngImage {
public:
  explicit PngImage(const std::filesystem::path& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str())) {}
  explicit PngImage(std::span<const unsigned char> bytes) {
    Reader reader{bytes, 0};
    surface_ = cairo_image_surface_create_from_png_stream(&Reader::read, &reader);
  }
  ~PngImage() { cairo_surface_destroy(surface_); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;

  // False when the bytes were not a PNG Cairo could decode.
  [[nodiscard]] bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  [[nodiscard]] int width() const { return cairo_image_surface_get_width(surface_); }
  [[nodiscard]] int height() const { return cairo_image_surface_get_height(surface_); }
  // 0x00RRGGBB (alpha dropped).
  [[nodiscard]] std::uint32_t pixel(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    std::uint32_t value = 0;
    std::memcpy(&value, data + static_cast<size_t>(y) * stride + static_cast<size_t>(x) * 4, 4);
    return value & 0xFFFFFFU;
  }
  // Pixels in `r` that are not white.
  [[nodiscard]] int inkedPixels(const PixelRect& r) const {
    int count = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        count += pixel(x, y) != 0xFFFFFFU ? 1 : 0;
      }
    }
    return count;
  }
  // Pixels that differ between two rectangles of the same size.
  [[nodiscard]] int differingPixels(const PixelRect& a, const PixelRect& b) const {
    int count = 0;
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        count += pixel(a.x + x, a.y + y) != pixel(b.x + x, b.y + y) ? 1 : 0;
      }
    }
    return count;
  }

  // Pixels in `r` that differ between this image and `other` (of the same size).
  [[nodiscard]] int differingPixels(const PixelRect& r, const PngImage& other) const {
    int count = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        count += pixel(x, y) != other.pixel(x, y) ? 1 : 0;
      }
    }
    return count;
  }

private:
  struct Reader {
    std::span<const unsigned char> bytes;
    size_t offset;
    static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
      auto* self = static_cast<Reader*>(closure);
      if (self->offset + length > self->bytes.size()) {
        return CAIRO_STATUS_READ_ERROR;
      }
      std::memcpy(data, self->bytes.data() + self->offset, length);
      self->offset += length;
      return CAIRO_STATUS_SUCCESS;
    }
  };
  cairo_surface_t* surface_ = nullptr;
};

} // namespace emotionize::test
