#include "preview/report_source.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/gltf_reader.hpp"
#include "io/gltf_writer.hpp"
#include "modify/dense_clip.hpp"
#include "modify/speed.hpp"
#include "preview/measured_change.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// The report in its own key order (emotions keep the order they were asked in).
Result<ordered_json> readReport(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Error{path.string(), "cannot open the report"};
  }
  std::stringstream text;
  text << in.rdbuf();
  ordered_json report = ordered_json::parse(text.str(), nullptr, false);
  if (report.is_discarded() || !report.is_object()) {
    return Error{path.string(), "not a JSON object (expected an emotionize report)"};
  }
  if (report.value("schema", "") != "emotionize-report/1") {
    return Error{path.string(), "/schema: expected \"emotionize-report/1\""};
  }
  return report;
}

// The JSON value at `pointer`, or an error naming it.
Result<const ordered_json*> at(const ordered_json& root, const std::string& pointer,
                               const fs::path& report) {
  const ordered_json::json_pointer p(pointer);
  if (!root.contains(p)) {
    return Error{report.string(), pointer + ": missing"};
  }
  return &root.at(p);
}

template <class T>
Result<T> get(const ordered_json& root, const std::string& pointer, const fs::path& report) {
  Result<const ordered_json*> node = at(root, pointer, report);
  if (!node) {
    return node.error();
  }
  try {
    return (*node)->get<T>();
  } catch (const nlohmann::json::exception&) {
    return Error{report.string(), pointer + ": unexpected type " + (*node)->type_name()};
  }
}

Result<fs::path> findInput(const ordered_json& report, const fs::path& reportPath,
                           const ReportPreviewOptions& options) {
  if (!options.input.empty()) {
    return options.input;
  }
  Result<std::string> given = get<std::string>(report, "/input/path", reportPath);
  if (!given) {
    return given.error();
  }
  const fs::path path(*given);
  if (fs::exists(path)) {
    return path;
  }
  if (path.is_relative() && fs::exists(reportPath.parent_path() / path)) {
    return reportPath.parent_path() / path;
  }
  return Error{reportPath.string(), "/input/path: '" + *given +
                                        "' not found (neither from the current folder nor the "
                                        "report's); give the input with --input"};
}

Result<HumanoidMapping> mappingFor(const ordered_json& report, const Skeleton& skeleton,
                                   const fs::path& reportPath, const fs::path& file) {
  HumanoidMapping mapping;
  Result<const ordered_json*> roles = at(report, "/mapping/roles", reportPath);
  if (!roles) {
    return roles.error();
  }
  for (const auto& [name, entry] : (*roles)->items()) {
    const std::optional<Role> role = roleFromName(name);
    if (!role || !entry.is_object() || !entry.contains("joint") || !entry["joint"].is_string()) {
      return Error{reportPath.string(),
                   "/mapping/roles/" + name + ": expected a role with a joint"};
    }
    const int joint = skeleton.find(entry["joint"].get<std::string>());
    if (joint < 0) {
      return Error{file.string(), "no joint '" + entry["joint"].get<std::string>() +
                                      "' (the report maps " + name + " to it)"};
    }
    mapping.roles[static_cast<int>(*role)] = {joint, MatchSource::user};
  }
  const auto vec = [&](const char* key) -> Result<glm::vec3> {
    Result<std::vector<float>> v =
        get<std::vector<float>>(report, std::string("/mapping/frame/") + key, reportPath);
    if (!v) {
      return v.error();
    }
    if (v->size() != 3) {
      return Error{reportPath.string(),
                   std::string("/mapping/frame/") + key + ": expected 3 numbers"};
    }
    return glm::vec3((*v)[0], (*v)[1], (*v)[2]);
  };
  Result<glm::vec3> up = vec("up");
  Result<glm::vec3> forward = vec("forward");
  Result<glm::vec3> right = vec("right");
  Result<float> height = get<float>(report, "/mapping/frame/height_m", reportPath);
  for (const Error* error :
       {up ? nullptr : &up.error(), forward ? nullptr : &forward.error(),
        right ? nullptr : &right.error(), height ? nullptr : &height.error()}) {
    if (error != nullptr) {
      return *error;
    }
  }
  mapping.frame = {*up, *forward, *right, *height};
  return mapping;
}

Result<Segmentation> segmentationFor(const ordered_json& animation, const std::string& pointer,
                                     const Skeleton& skeleton, const fs::path& reportPath) {
  Segmentation segmentation;
  Result<std::string> role = get<std::string>(animation, "/main_effector/role", reportPath);
  if (!role) {
    return Error{reportPath.string(), pointer + role.error().what};
  }
  segmentation.main_effector = roleFromName(*role).value_or(Role::rightHand);
  if (animation.contains("main_effector") &&
      animation["main_effector"].value("joint", ordered_json()).is_string()) {
    segmentation.main_effector_joint =
        skeleton.find(animation["main_effector"]["joint"].get<std::string>());
  }
  try {
    for (const ordered_json& p : animation.at("periods")) {
      const std::string category = p.at("category").get<std::string>();
      segmentation.periods.push_back({p.at("start_frame").get<int>(), p.at("end_frame").get<int>(),
                                      category == "outgoing"   ? PeriodCategory::outgoing
                                      : category == "incoming" ? PeriodCategory::incoming
                                                               : PeriodCategory::hold});
    }
    for (const ordered_json& c : animation.at("foot_contacts")) {
      segmentation.contacts.push_back(
          {c.at("side").get<std::string>() == "left" ? Side::left : Side::right,
           c.at("start_frame").get<int>(), c.at("end_frame").get<int>()});
    }
  } catch (const nlohmann::json::exception& e) {
    return Error{reportPath.string(), pointer + ": periods or foot_contacts: " + e.what()};
  }
  return segmentation;
}

Result<std::vector<unsigned char>> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Error{path.string(), "cannot open the file"};
  }
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

const Clip* clipNamed(const MotionFile& file, const std::string& name) {
  for (const Clip& clip : file.clips) {
    if (clip.name == name) {
      return &clip;
    }
  }
  return nullptr;
}

Result<PreviewRow> variantRow(const std::string& name, const ordered_json& entry,
                              const std::string& pointer, const ordered_json& report,
                              const fs::path& reportPath, const PreviewRow& source) {
  Result<std::string> output = get<std::string>(entry, "/output", reportPath);
  if (!output) {
    return Error{reportPath.string(), pointer + "/output: missing"};
  }
  const fs::path path = reportPath.parent_path() / *output;
  Result<MotionFile> file = readGltf(path);
  if (!file) {
    return file.error();
  }
  // The variant's animation in its file (emotions.<name>.animation; reports without it name the
  // variant as its source).
  const std::string animationName = entry.value("animation", source.clip.name);
  const Clip* clip = clipNamed(*file, animationName);
  if (clip == nullptr) {
    return Error{path.string(), "no animation '" + animationName + "'"};
  }
  Result<HumanoidMapping> mapping = mappingFor(report, clip->skeleton, reportPath, path);
  if (!mapping) {
    return mapping.error();
  }
  // The warp's knots: every period boundary, in source frames (the animation's periods) and in
  // output frames (this emotion's periods, seconds from the clip's start).
  // The report rounds times to 0.1 ms, a few thousandths of a frame; knots are snapped to a
  // hundredth of a frame, so a warp that kept the timing (neutral, or --skip speed) comes back
  // as the identity rather than a warp a hair off it.
  std::vector<double> sourceKnots;
  std::vector<double> outputKnots;
  const double start = source.clip.start_time_s;
  const auto outputFrame = [&](const ordered_json& seconds) {
    return std::round((seconds.get<double>() - start) * clip->fps * 100.0) / 100.0;
  };
  try {
    const ordered_json& periods = entry.at("periods");
    if (periods.size() != source.segmentation.periods.size()) {
      return Error{reportPath.string(),
                   pointer + "/periods: expected one per period of the animation"};
    }
    for (size_t i = 0; i < periods.size(); ++i) {
      const Period& p = source.segmentation.periods[i];
      if (i == 0) {
        sourceKnots.push_back(p.start_frame);
        outputKnots.push_back(outputFrame(periods[i].at("output_start_s")));
      }
      sourceKnots.push_back(p.end_frame);
      outputKnots.push_back(outputFrame(periods[i].at("output_end_s")));
    }
  } catch (const nlohmann::json::exception& e) {
    return Error{reportPath.string(), pointer + "/periods: " + e.what()};
  }
  PreviewRow row;
  row.name = name;
  row.warp = piecewiseLinearWarp(sourceKnots, outputKnots, source.clip.frameCount(),
                                 clip->frameCount(), clip->fps);
  row.segmentation = warpSegmentation(source.segmentation, row.warp);
  const int effector = source.segmentation.main_effector_joint;
  row.segmentation.main_effector_joint =
      effector >= 0 ? clip->skeleton.find(source.clip.skeleton.names[effector]) : -1;
  row.change = measuredChangeFrom(entry.value("measured", ordered_json::object()));
  Result<std::vector<unsigned char>> bytes = readBytes(path);
  if (!bytes) {
    return bytes.error();
  }
  row.gltf = std::move(bytes.value());
  row.mapping = std::move(mapping.value());
  row.clip = *clip;
  return row;
}

} // namespace

TimeWarp piecewiseLinearWarp(const std::vector<double>& sourceKnots,
                             const std::vector<double>& outputKnots, int sourceFrames,
                             int outputFrames, double outputFps) {
  TimeWarp warp;
  warp.output_fps = outputFps;
  const double lastSource = std::max(0, sourceFrames - 1);
  for (int k = 0; k < outputFrames; ++k) {
    double source = k;
    const auto upper = std::upper_bound(outputKnots.begin(), outputKnots.end(), double(k));
    if (outputKnots.size() >= 2) {
      const size_t i = std::clamp<size_t>(static_cast<size_t>(upper - outputKnots.begin()), 1,
                                          outputKnots.size() - 1);
      const double span = outputKnots[i] - outputKnots[i - 1];
      const double t = span > 0.0 ? (k - outputKnots[i - 1]) / span : 1.0;
      source = sourceKnots[i - 1] + std::clamp(t, 0.0, 1.0) * (sourceKnots[i] - sourceKnots[i - 1]);
    }
    source =
        std::clamp(source, warp.source_frame.empty() ? 0.0 : warp.source_frame.back(), lastSource);
    warp.source_frame.push_back(source);
  }
  if (!warp.source_frame.empty()) {
    warp.source_frame.front() = 0.0;
    warp.source_frame.back() = lastSource;
  }
  return warp;
}

Result<PreviewInput> previewFromReport(const fs::path& reportPath,
                                       const ReportPreviewOptions& options) {
  Result<ordered_json> report = readReport(reportPath);
  if (!report) {
    return report.error();
  }
  Result<fs::path> inputPath = findInput(*report, reportPath, options);
  if (!inputPath) {
    return inputPath.error();
  }
  Result<MotionFile> input = readMotionFile(*inputPath, options.read);
  if (!input) {
    return input.error();
  }
  Result<const ordered_json*> animations = at(*report, "/animations", reportPath);
  if (!animations) {
    return animations.error();
  }
  size_t index = 0;
  std::string names;
  for (; index < (*animations)->size(); ++index) {
    const std::string name = (**animations)[index].value("name", "");
    if (options.clip.empty() || name == options.clip) {
      break;
    }
    names += (index == 0 ? "'" : ", '") + name + "'";
  }
  if (index == (*animations)->size()) {
    return Error{reportPath.string(), "--preview-clip '" + options.clip +
                                          "': no animation of that name (the report has " + names +
                                          ")"};
  }
  const ordered_json& animation = (**animations)[index];
  const std::string pointer = "/animations/" + std::to_string(index);
  const Clip* named = clipNamed(*input, animation.value("name", ""));
  if (named == nullptr) {
    return Error{inputPath->string(), "no animation '" + animation.value("name", "") +
                                          "' (the report's " + pointer + ")"};
  }

  PreviewInput preview;
  preview.input_name = inputPath->filename().string();
  PreviewRow source;
  source.name = kSourceRowName;
  // As the conversion did before anything else, a clip keyed sparser than kMinClipFps is
  // resampled (modify/dense_clip.hpp): the report's frames count at the dense rate.
  source.clip = densified(*named).value_or(*named);
  Result<HumanoidMapping> mapping =
      mappingFor(*report, source.clip.skeleton, reportPath, *inputPath);
  if (!mapping) {
    return mapping.error();
  }
  source.mapping = std::move(mapping.value());
  source.warp = identityWarp(source.clip);
  Result<Segmentation> segmentation =
      segmentationFor(animation, pointer, source.clip.skeleton, reportPath);
  if (!segmentation) {
    return segmentation.error();
  }
  source.segmentation = std::move(segmentation.value());
  const GltfContainer container =
      input->format == MotionFormat::gltf ? GltfContainer::gltf : GltfContainer::glb;
  Result<std::vector<unsigned char>> gltf =
      encodeGltf({source.clip}, input->gltf.get(), {container, true, {}, {}});
  if (!gltf) {
    return gltf.error();
  }
  source.gltf = std::move(gltf.value());
  preview.rows.push_back(std::move(source));

  const ordered_json emotions = animation.value("emotions", ordered_json::object());
  for (const auto& [name, entry] : emotions.items()) {
    Result<PreviewRow> row = variantRow(name, entry, pointer + "/emotions/" + name, *report,
                                        reportPath, preview.rows.front());
    if (!row) {
      return row.error();
    }
    preview.rows.push_back(std::move(row.value()));
  }
  return preview;
}

} // namespace emotionize
