#include "pipeline/report.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "pipeline/report_json.hpp"
#include "segment/segmentation_json.hpp"

namespace emotionize {
namespace {

using nlohmann::ordered_json;

std::string formatName(const std::filesystem::path& input) {
  std::string extension = input.extension().string();
  if (!extension.empty()) {
    extension.erase(0, 1);
  }
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// x rounded to 6 significant digits (through its decimal text, so the stored double is the
// one nearest to that decimal and prints back as it). to_chars gives printf's "%.6g" text and
// from_chars reads it back correctly rounded, as strtod does, without a locale or a format
// string to interpret.
double roundSignificant(double x) {
  if (!std::isfinite(x) || x == 0.0) {
    return x == 0.0 ? 0.0 : x; // also turns -0 into 0
  }
  char text[32];
  const char* end = std::to_chars(text, text + sizeof text, x, std::chars_format::general, 6).ptr;
  double rounded = x;
  std::from_chars(text, end, rounded);
  return rounded;
}

void roundNumbers(ordered_json& node) {
  if (node.is_number_float()) {
    node = roundSignificant(node.get<double>());
  } else if (node.is_structured()) {
    for (ordered_json& child : node) {
      roundNumbers(child);
    }
  }
}

} // namespace

ordered_json buildReport(const std::filesystem::path& input, const ordered_json& mapping,
                         const std::vector<ReportAnimation>& animations) {
  ordered_json report = ordered_json::object();
  report["schema"] = kReportSchema;
  report["input"] = {{"path", input.generic_string()}, {"format", formatName(input)}};
  report["mapping"] = mapping;
  ordered_json list = ordered_json::array();
  for (const ReportAnimation& animation : animations) {
    if (animation.clip == nullptr || animation.segmentation == nullptr) {
      continue;
    }
    const Clip& clip = *animation.clip;
    ordered_json entry = ordered_json::object();
    entry["name"] = clip.name;
    entry["fps"] = clip.fps;
    entry["frames"] = clip.frameCount();
    entry["duration_s"] = clip.duration();
    entry["start_s"] = clip.start_time_s;
    const ordered_json segmentation = segmentationToJson(*animation.segmentation, clip);
    for (const auto& [key, value] : segmentation.items()) {
      entry[key] = value;
    }
    ordered_json emotions = ordered_json::object();
    for (const ReportEmotion& emotion : animation.emotions) {
      emotions[emotion.name] =
          emotionToJson(emotion.output, emotion.animation, emotion.summary, emotion.constraints,
                        emotion.quality, emotion.perceptual);
    }
    entry["emotions"] = std::move(emotions);
    list.push_back(std::move(entry));
  }
  report["animations"] = std::move(list);
  return report;
}

std::string formatReport(const ordered_json& report) {
  ordered_json copy = report;
  roundNumbers(copy);
  // Joint and clip names come from input files as any bytes; the report shows what is not
  // UTF-8 as U+FFFD rather than fail.
  return copy.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

} // namespace emotionize
