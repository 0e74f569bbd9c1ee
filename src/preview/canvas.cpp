#include "preview/canvas.hpp"

#include <cairo.h>

namespace emotionize {
namespace {

void setColour(cairo_t* cr, const Rgb& colour, double alpha = 1.0) {
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, alpha);
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* bytes = static_cast<std::vector<unsigned char>*>(closure);
  bytes->insert(bytes->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

} // namespace

Canvas::Canvas(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height)),
      cr_(cairo_create(surface_)) {
  cairo_set_source_rgb(cr_, 1.0, 1.0, 1.0);
  cairo_paint(cr_);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::fillRect(double x, double y, double width, double height, const Rgb& colour,
                      double alpha) {
  setColour(cr_, colour, alpha);
  cairo_rectangle(cr_, x, y, width, height);
  cairo_fill(cr_);
}

void Canvas::strokeRect(double x, double y, double width, double height, const Rgb& colour,
                        double lineWidth) {
  setColour(cr_, colour);
  cairo_set_line_width(cr_, lineWidth);
  cairo_rectangle(cr_, x, y, width, height);
  cairo_stroke(cr_);
}

void Canvas::line(double x0, double y0, double x1, double y1, const Rgb& colour, double width,
                  bool dashed) {
  setColour(cr_, colour);
  cairo_set_line_width(cr_, width);
  const double dash[] = {4.0, 4.0};
  cairo_set_dash(cr_, dash, dashed ? 2 : 0, 0.0);
  cairo_move_to(cr_, x0, y0);
  cairo_line_to(cr_, x1, y1);
  cairo_stroke(cr_);
  cairo_set_dash(cr_, nullptr, 0, 0.0);
}

void Canvas::polyline(const std::vector<double>& x, const std::vector<double>& y, const Rgb& colour,
                      double width) {
  if (x.empty()) {
    return;
  }
  setColour(cr_, colour);
  cairo_set_line_width(cr_, width);
  cairo_move_to(cr_, x[0], y[0]);
  for (size_t i = 1; i < x.size() && i < y.size(); ++i) {
    cairo_line_to(cr_, x[i], y[i]);
  }
  cairo_stroke(cr_);
}

void Canvas::fillCircle(double x, double y, double radius, const Rgb& colour) {
  setColour(cr_, colour);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, x, y, radius, 0.0, 6.283185307179586);
  cairo_fill(cr_);
}

void Canvas::strokeCircle(double x, double y, double radius, const Rgb& colour, double lineWidth) {
  setColour(cr_, colour);
  cairo_set_line_width(cr_, lineWidth);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, x, y, radius, 0.0, 6.283185307179586);
  cairo_stroke(cr_);
}

void Canvas::text(double x, double y, const std::string& text, double size, const Rgb& colour,
                  TextAlign align, bool bold) {
  cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  double left = x;
  if (align == TextAlign::centre) {
    left = x - extents.x_advance / 2.0;
  } else if (align == TextAlign::right) {
    left = x - extents.x_advance;
  }
  setColour(cr_, colour);
  cairo_move_to(cr_, left, y);
  cairo_show_text(cr_, text.c_str());
}

void Canvas::clipTo(double x, double y, double width, double height) {
  cairo_save(cr_);
  cairo_rectangle(cr_, x, y, width, height);
  cairo_clip(cr_);
}

void Canvas::resetClip() {
  cairo_restore(cr_);
}

Result<std::vector<unsigned char>> Canvas::png() const {
  cairo_surface_flush(surface_);
  std::vector<unsigned char> bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface_, appendBytes, &bytes);
  if (status != CAIRO_STATUS_SUCCESS) {
    return Error{"preview",
                 std::string("cannot encode the PNG: ") + cairo_status_to_string(status)};
  }
  return bytes;
}

} // namespace emotionize
