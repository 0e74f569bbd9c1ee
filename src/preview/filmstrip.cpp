#include "preview/filmstrip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "preview/canvas.hpp"
#include "preview/effector_speed.hpp"
#include "preview/filmstrip_layout.hpp"
#include "preview/matched_moments.hpp"
#include "preview/side_view.hpp"

namespace emotionize {
namespace {

constexpr Rgb kInk{0.1, 0.1, 0.1};
constexpr Rgb kMuted{0.42, 0.42, 0.42};
constexpr Rgb kRule{0.80, 0.80, 0.80};
constexpr Rgb kFloor{0.55, 0.55, 0.55};

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// The largest of 1, 2, 2.5 or 5 times a power of ten that puts about `ticks` ticks on `span`.
double niceStep(double span, int ticks) {
  const double raw = span / std::max(1, ticks);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= raw) {
      return m * power;
    }
  }
  return 10.0 * power;
}

bool planted(const Segmentation& segmentation, Side side, int frame) {
  return std::any_of(segmentation.contacts.begin(), segmentation.contacts.end(),
                     [&](const FootContact& c) {
                       return c.side == side && c.start_frame <= frame && frame <= c.end_frame;
                     });
}

Rgb sideColour(Side side) {
  return side == Side::left ? kLeftColour : side == Side::right ? kRightColour : kCentreColour;
}

struct Scale {
  double pixels_per_metre = 100.0;
  float floor_m = 0.0F;
};

void drawPose(Canvas& canvas, const PixelRect& cell, const PreviewRow& row, double outputFrame,
              const Scale& scale) {
  const SideViewPose pose = sideViewPose(row.clip, row.mapping, outputFrame);
  const double centreX = cell.x + cell.width / 2.0;
  const double floorY = cell.y + cell.height - 30.0;
  const auto px = [&](const glm::vec2& p) {
    return centreX + (p.x - pose.hips.x) * scale.pixels_per_metre;
  };
  const auto py = [&](const glm::vec2& p) {
    return floorY - (p.y - scale.floor_m) * scale.pixels_per_metre;
  };
  canvas.line(cell.x + 6, floorY, cell.x + cell.width - 6, floorY, kFloor, 1.5);
  const int frame = static_cast<int>(std::lround(outputFrame));
  for (const auto& [side, foot] :
       {std::pair{Side::left, pose.left_foot}, std::pair{Side::right, pose.right_foot}}) {
    if (foot && planted(row.segmentation, side, frame)) {
      canvas.fillRect(px(*foot) - 9, floorY - 1, 18, 6, sideColour(side));
    }
  }
  canvas.clipTo(cell.x, cell.y, cell.width, cell.height - 22);
  for (const SideViewBone& bone : pose.bones) {
    canvas.line(px(bone.from), py(bone.from), px(bone.to), py(bone.to), sideColour(bone.side), 3.0);
  }
  canvas.fillCircle(px(pose.hips), py(pose.hips), 3.5, kCentreColour);
  if (pose.head_centre) {
    canvas.strokeCircle(px(*pose.head_centre), py(*pose.head_centre), 0.1 * scale.pixels_per_metre,
                        kCentreColour, 2.5);
  }
  canvas.resetClip();
  const double seconds = outputFrame / row.clip.fps;
  canvas.text(centreX, cell.y + cell.height - 8, "t = " + format("%.2f s", seconds), 13, kMuted,
              TextAlign::centre);
}

void drawGrid(Canvas& canvas, const FilmstripLayout& layout, const PreviewInput& input,
              const Scale& scale) {
  const Clip& source = input.rows.front().clip;
  const std::vector<double> sourceFrames = matchedSourceFrames(source.frameCount());
  for (int c = 0; c < kMatchedMoments; ++c) {
    const PixelRect top = layout.cell(0, c);
    canvas.text(top.x + top.width / 2.0, top.y - 9,
                "source " + format("%.2f s", sourceFrames[c] / source.fps), 13, kInk,
                TextAlign::centre);
  }
  for (int r = 0; r < layout.rows; ++r) {
    const PreviewRow& row = input.rows[r];
    const PixelRect first = layout.cell(r, 0);
    const Rgb colour = rowColour(row.name, r);
    canvas.fillRect(layout.grid.x, first.y + 8, 6, first.height - 16, colour);
    // Clipped to the label column, so a long name never reaches into the first cell.
    canvas.clipTo(layout.grid.x, first.y, first.x - layout.grid.x - 4, first.height);
    canvas.text(layout.grid.x + 12, first.y + first.height / 2.0 - 8, row.name, 16, colour,
                TextAlign::left, true);
    canvas.text(layout.grid.x + 12, first.y + first.height / 2.0 + 14,
                format("%.2f s", row.clip.duration()), 14, kMuted);
    canvas.resetClip();
    const std::vector<double> frames = matchedOutputFrames(row.warp, sourceFrames);
    for (int c = 0; c < kMatchedMoments; ++c) {
      const PixelRect cell = layout.cell(r, c);
      canvas.strokeRect(cell.x + 0.5, cell.y + 0.5, cell.width - 1, cell.height - 1, kRule);
      drawPose(canvas, cell, row, frames[c], scale);
    }
  }
}

struct TimeAxis {
  PixelRect area;
  double seconds = 1.0;
  [[nodiscard]] double x(double t) const { return area.x + t / seconds * area.width; }
};

void drawTimeTicks(Canvas& canvas, const TimeAxis& axis, int top, int bottom) {
  const double step = niceStep(axis.seconds, 10);
  for (double t = 0.0; t <= axis.seconds + 1e-9; t += step) {
    canvas.line(axis.x(t), top, axis.x(t), bottom, kRule, 1.0);
  }
}

void drawSpeedPlot(Canvas& canvas, const FilmstripLayout& layout, const PreviewInput& input,
                   const TimeAxis& axis) {
  const PixelRect& plot = layout.speed_plot;
  std::vector<std::vector<float>> speeds;
  float top = 0.1F;
  for (const PreviewRow& row : input.rows) {
    speeds.push_back(effectorSpeed(row.clip, row.mapping, row.segmentation.main_effector_joint));
    for (const float v : speeds.back()) {
      top = std::max(top, v);
    }
  }
  const double yStep = niceStep(top, 5);
  const double yMax = std::ceil(top * 1.05 / yStep) * yStep;
  const auto y = [&](double v) { return plot.y + plot.height - v / yMax * plot.height; };

  const PreviewRow& source = input.rows.front();
  const int joint = source.segmentation.main_effector_joint;
  const std::string effector =
      std::string(roleName(source.segmentation.main_effector)) +
      (joint >= 0 ? " (" + source.clip.skeleton.names[joint] + ")" : std::string(" (unmapped)"));
  canvas.text(layout.grid.x, plot.y - 12,
              "Speed of the main end effector, " + effector + ", relative to the body", 16, kInk,
              TextAlign::left, true);
  drawTimeTicks(canvas, axis, plot.y, plot.y + plot.height);
  for (double v = 0.0; v <= yMax + 1e-9; v += yStep) {
    canvas.line(plot.x, y(v), plot.x + plot.width, y(v), kRule, 1.0);
    canvas.text(plot.x - 8, y(v) + 5, format("%.2f", v), 13, kMuted, TextAlign::right);
  }
  canvas.text(plot.x - 60, plot.y + plot.height / 2.0, "m/s", 14, kInk, TextAlign::right);
  canvas.strokeRect(plot.x + 0.5, plot.y + 0.5, plot.width - 1, plot.height - 1, kMuted);
  const double tickStep = niceStep(axis.seconds, 10);
  for (double t = 0.0; t <= axis.seconds + 1e-9; t += tickStep) {
    canvas.text(axis.x(t), plot.y + plot.height + 18, format("%g", t), 13, kMuted,
                TextAlign::centre);
  }
  canvas.text(plot.x + plot.width, plot.y + plot.height + 36, "time in each row's own clip (s)", 14,
              kInk, TextAlign::right);
  // Variants first, the source last so its line stays visible where they agree.
  for (int r = static_cast<int>(input.rows.size()) - 1; r >= 0; --r) {
    const PreviewRow& row = input.rows[r];
    std::vector<double> xs;
    std::vector<double> ys;
    for (size_t k = 0; k < speeds[r].size(); ++k) {
      xs.push_back(axis.x(static_cast<double>(k) / row.clip.fps));
      ys.push_back(y(speeds[r][k]));
    }
    canvas.polyline(xs, ys, rowColour(row.name, r), r == 0 ? 2.5 : 2.0);
  }
}

Rgb categoryColour(PeriodCategory category) {
  switch (category) {
  case PeriodCategory::outgoing: return kOutgoingColour;
  case PeriodCategory::incoming: return kIncomingColour;
  case PeriodCategory::hold: return kHoldColour;
  }
  return kHoldColour;
}

void drawBands(Canvas& canvas, const FilmstripLayout& layout, const PreviewInput& input,
               const TimeAxis& axis) {
  for (int r = 0; r < layout.rows; ++r) {
    const PreviewRow& row = input.rows[r];
    const PixelRect band = layout.band(r);
    const double fps = row.clip.fps;
    canvas.text(band.x - 10, band.y + band.height / 2.0 + 5, row.name, 14, rowColour(row.name, r),
                TextAlign::right, true);
    const double top = band.y + 3;
    const double height = band.height - 6;
    for (const Period& p : row.segmentation.periods) {
      const double x0 = axis.x(p.start_frame / fps);
      const double x1 = axis.x(p.end_frame / fps);
      canvas.fillRect(x0, top, x1 - x0, height, categoryColour(p.category));
      canvas.line(x0, top, x0, top + height, kInk, 1.5);
      canvas.line(x1, top, x1, top + height, kInk, 1.5);
    }
    for (const FootContact& c : row.segmentation.contacts) {
      const double x0 = axis.x(c.start_frame / fps);
      const double x1 = axis.x(c.end_frame / fps);
      const double y = c.side == Side::left ? top + 3 : top + height - 9;
      canvas.fillRect(x0, y, std::max(2.0, x1 - x0), 6, sideColour(c.side));
    }
  }
}

void swatch(Canvas& canvas, double& x, double y, const Rgb& colour, const std::string& label,
            double width = 22) {
  canvas.fillRect(x, y - 11, width, 12, colour);
  canvas.text(x + width + 6, y, label, 14, kInk);
  x += width + 14 + 8.5 * static_cast<double>(label.size());
}

std::string ratio(const std::optional<double>& value) {
  return value ? format("\xC3\x97%.2f", *value) : std::string("n/a");
}

std::string changeLine(const PreviewRow& row, const PreviewRow& source) {
  std::string line = row.name + ":  duration " + format("%.2f", source.clip.duration()) +
                     " \xE2\x86\x92 " + format("%.2f s", row.clip.duration());
  if (!row.change) {
    return line;
  }
  const MeasuredChange& m = *row.change;
  line += " (" + ratio(m.duration_ratio) + ")   effector speed " + ratio(m.effector_speed_ratio) +
          "   range A " + ratio(m.range_ratio[0]) + ", B " + ratio(m.range_ratio[1]) + ", C " +
          ratio(m.range_ratio[2]) + "   head pitch " +
          format("%+.1f\xC2\xB0", m.head_pitch_change_deg) + "   spine pitch " +
          format("%+.1f\xC2\xB0", m.spine_pitch_change_deg);
  return line;
}

void drawCaption(Canvas& canvas, const FilmstripLayout& layout, const PreviewInput& input) {
  const PixelRect& area = layout.caption;
  double x = area.x;
  const double y = area.y + 18;
  for (size_t r = 0; r < input.rows.size(); ++r) {
    swatch(canvas, x, y, rowColour(input.rows[r].name, static_cast<int>(r)), input.rows[r].name,
           22);
  }
  x += 20;
  swatch(canvas, x, y, kOutgoingColour, "outgoing period");
  swatch(canvas, x, y, kIncomingColour, "incoming period");
  swatch(canvas, x, y, kHoldColour, "hold");
  swatch(canvas, x, y, kLeftColour, "left foot planted / left limbs");
  swatch(canvas, x, y, kRightColour, "right foot planted / right limbs");
  double lineY = area.y + 40 + 18;
  canvas.text(area.x, lineY,
              "Measured changes against the source (report; ratios after/before, posture "
              "in degrees, + = forward):",
              14, kInk, TextAlign::left, true);
  for (size_t r = 1; r < input.rows.size(); ++r) {
    lineY += 22;
    canvas.text(area.x + 12, lineY, changeLine(input.rows[r], input.rows.front()), 14,
                rowColour(input.rows[r].name, static_cast<int>(r)));
  }
}

} // namespace

Result<std::vector<unsigned char>> drawFilmstrip(const PreviewInput& input) {
  if (input.rows.empty()) {
    return Error{input.input_name, "nothing to preview"};
  }
  const FilmstripLayout layout = filmstripLayout(static_cast<int>(input.rows.size()));
  Canvas canvas(layout.width, layout.height);
  const PreviewRow& source = input.rows.front();

  Scale scale;
  scale.floor_m = floorHeight(source.clip, source.mapping);
  scale.pixels_per_metre = (layout.cell_height - 60.0) /
                           std::max(0.5, static_cast<double>(source.mapping.frame.height_m));
  canvas.text(layout.title.x, layout.title.y + 22,
              input.input_name + "  \xE2\x80\x94  animation '" + source.clip.name + "'", 22, kInk,
              TextAlign::left, true);
  canvas.text(layout.title.x, layout.title.y + 48,
              std::to_string(source.clip.frameCount()) + " frames" + " at " +
                  format("%g fps", source.clip.fps) + ", " +
                  format("%.2f s", source.clip.duration()) +
                  ". Poses from the character's left side (facing right) at the same source "
                  "moments in every row, one scale (" +
                  format("%.0f px per metre", scale.pixels_per_metre) +
                  "), grey line = floor, bars on it = planted feet.",
              14, kMuted);
  drawGrid(canvas, layout, input, scale);

  TimeAxis axis{layout.speed_plot, 0.1};
  for (const PreviewRow& row : input.rows) {
    axis.seconds = std::max(axis.seconds, row.clip.duration());
  }
  drawSpeedPlot(canvas, layout, input, axis);
  drawBands(canvas, layout, input, axis);
  drawCaption(canvas, layout, input);
  return canvas.png();
}

} // namespace emotionize
