#pragma once
// A small drawing surface over Cairo for the filmstrip: an RGB image of a fixed size, white to
// start with, with the few primitives the picture needs and PNG encoding. Coordinates are
// pixels from the top left; text is DejaVu Sans (or the system's sans-serif) at a pixel size.

#include <string>
#include <vector>

#include "core/result.hpp"
#include "preview/row_colours.hpp"

struct _cairo;
struct _cairo_surface;

namespace emotionize {

enum class TextAlign { left, centre, right };

class Canvas {
public:
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  Canvas(Canvas&&) = delete;
  Canvas& operator=(Canvas&&) = delete;

  void fillRect(double x, double y, double width, double height, const Rgb& colour,
                double alpha = 1.0);
  void strokeRect(double x, double y, double width, double height, const Rgb& colour,
                  double lineWidth = 1.0);
  void line(double x0, double y0, double x1, double y1, const Rgb& colour, double width,
            bool dashed = false);
  // An open polyline through the points (x[i], y[i]).
  void polyline(const std::vector<double>& x, const std::vector<double>& y, const Rgb& colour,
                double width);
  void fillCircle(double x, double y, double radius, const Rgb& colour);
  void strokeCircle(double x, double y, double radius, const Rgb& colour, double lineWidth);
  // `y` is the text's baseline.
  void text(double x, double y, const std::string& text, double size, const Rgb& colour,
            TextAlign align = TextAlign::left, bool bold = false);
  // Clip later drawing to a rectangle until resetClip().
  void clipTo(double x, double y, double width, double height);
  void resetClip();

  // The image as PNG bytes; an error when Cairo failed (out of memory).
  [[nodiscard]] Result<std::vector<unsigned char>> png() const;

private:
  _cairo_surface* surface_;
  _cairo* cr_;
};

} // namespace emotionize
