#include "preview/filmstrip_layout.hpp"

namespace emotionize {
namespace {

constexpr int kMargin = 20;
constexpr int kLabelWidth = 150; // row names left of the grid and the bands
constexpr int kTitleHeight = 64;
constexpr int kHeaderHeight = 28; // source time above each column
constexpr int kCellHeight = 220;
constexpr int kPlotTitleHeight = 34;
constexpr int kPlotHeight = 240;
constexpr int kAxisHeight = 40; // time ticks and unit under the plot
constexpr int kBandHeight = 30;
constexpr int kLegendHeight = 40;
constexpr int kCaptionLineHeight = 22;

} // namespace

PixelRect FilmstripLayout::cell(int row, int column) const {
  return {grid.x + kLabelWidth + column * cell_width, grid.y + kHeaderHeight + row * cell_height,
          cell_width, cell_height};
}

PixelRect FilmstripLayout::band(int row) const {
  return {bands.x, bands.y + row * kBandHeight, bands.width, kBandHeight};
}

FilmstripLayout filmstripLayout(int rows) {
  FilmstripLayout l;
  l.rows = rows;
  l.width = kFilmstripWidth;
  const int inner = l.width - 2 * kMargin;
  l.title = {kMargin, kMargin, inner, kTitleHeight};
  l.cell_width = (inner - kLabelWidth) / kMatchedMoments;
  l.cell_height = kCellHeight;
  l.grid = {kMargin, l.title.y + l.title.height, inner, kHeaderHeight + rows * kCellHeight};
  const int plotTop = l.grid.y + l.grid.height + kPlotTitleHeight;
  l.speed_plot = {kMargin + kLabelWidth, plotTop, l.cell_width * kMatchedMoments, kPlotHeight};
  l.bands = {l.speed_plot.x, plotTop + kPlotHeight + kAxisHeight, l.speed_plot.width,
             rows * kBandHeight};
  l.caption = {kMargin, l.bands.y + l.bands.height + 12, inner,
               kLegendHeight + kCaptionLineHeight * (rows + 1)};
  l.height = l.caption.y + l.caption.height + kMargin;
  return l;
}

} // namespace emotionize
