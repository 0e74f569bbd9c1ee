#pragma once
// Where everything sits on the filmstrip picture ({stem}.preview.png), in pixels from the top
// left. The width is fixed; the height grows with the number of rows (the source and each
// variant): title, the pose grid (one row per variant, kMatchedMoments columns), the speed
// plot, one band per row with its periods and foot contacts, the legend and the caption (one
// line per variant).

#include "preview/matched_moments.hpp"

namespace emotionize {

struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct FilmstripLayout {
  int width = 0;
  int height = 0;
  int rows = 0;
  PixelRect title;
  PixelRect grid;     // every pose cell, with the row labels to its left
  int cell_width = 0; // pose cell (r, c) = cell(r, c)
  int cell_height = 0;
  PixelRect speed_plot; // axes area of the speed plot (tick labels outside it)
  PixelRect bands;      // one band per row under the plot, same time axis
  PixelRect caption;    // legend and measured changes

  [[nodiscard]] PixelRect cell(int row, int column) const;
  [[nodiscard]] PixelRect band(int row) const;
};

inline constexpr int kFilmstripWidth = 1600;

// rows >= 1.
[[nodiscard]] FilmstripLayout filmstripLayout(int rows);

} // namespace emotionize
