#include "io/bvh_reader.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/bounded_file.hpp"
#include "core/pose.hpp"
#include "io/bvh_layout.hpp"
#include "io/bvh_lexer.hpp"

namespace emotionize {

namespace {

using Channel = BvhChannel;
constexpr const auto& kChannelNames = kBvhChannelNames;
constexpr long long kMaxChannelsPerJoint = 6;
// The most joint transforms one clip may hold (670 MB, as for glTF): beyond that a file is
// refused rather than exhausting memory.
constexpr unsigned long long kMaxTransforms = 1ULL << 24;
// Frame times outside this range are refused: below it the rate (and every kernel and sample
// count derived from it) explodes, above it key times lose meaning.
constexpr double kMinFrameTimeS = 1e-4; // 10000 fps
constexpr double kMaxFrameTimeS = 10.0; // 0.1 fps

struct BvhJoint {
  std::string name; // empty for an End Site until the hierarchy is complete
  int parent = -1;
  glm::dvec3 offset{0.0};
  std::vector<Channel> channels;
  int first_channel = 0; // index of its first value in a frame line
  bool is_end_site = false;
};

struct BvhHierarchy {
  std::vector<BvhJoint> joints;
  int channel_count = 0;
};

// "expected X, found 'token'" (or "found end of file"), located at the token.
Error expected(const BvhLexer& lex, std::string_view token, const std::string& what) {
  return lex.errorAt(token.data(), "expected " + what + ", found " + describeToken(token));
}

std::string formatNumber(double value, int digits = 4) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.*g", digits, value);
  return buffer.data();
}

// Parses the hierarchy section, from HIERARCHY up to and including the MOTION keyword.
// Iterative (an explicit stack of open joints), so deep nesting cannot exhaust the call stack.
class HierarchyParser {
public:
  explicit HierarchyParser(BvhLexer& lex) : lex_(lex) {}

  Result<BvhHierarchy> parse() {
    if (const std::string_view token = lex_.nextToken(); token != "HIERARCHY") {
      return expected(lex_, token, "HIERARCHY");
    }
    std::string_view token = lex_.nextToken();
    if (token != "ROOT") {
      return expected(lex_, token, "ROOT");
    }
    while (token == "ROOT") {
      if (Status status = parseRoot(); !status) {
        return status.error();
      }
      token = lex_.nextToken();
    }
    if (token != "MOTION") {
      return expected(lex_, token, "ROOT or MOTION");
    }
    if (hierarchy_.channel_count == 0) {
      return lex_.errorAt(token.data(), "expected at least one channel in the hierarchy");
    }
    return std::move(hierarchy_);
  }

private:
  // One ROOT block with everything nested in it; the ROOT keyword has been read.
  Status parseRoot() {
    std::vector<int> open;
    if (Status status = openJoint(-1, false, open); !status) {
      return status;
    }
    while (!open.empty()) {
      const std::string_view token = lex_.nextToken();
      const bool inEndSite = hierarchy_.joints[open.back()].name.empty();
      if (token == "}") {
        open.pop_back();
      } else if (token == "JOINT" && !inEndSite) {
        if (Status status = openJoint(open.back(), false, open); !status) {
          return status;
        }
      } else if (token == "End" && !inEndSite) {
        if (const std::string_view site = lex_.nextToken(); site != "Site") {
          return expected(lex_, site, "'Site' after 'End'");
        }
        if (Status status = openJoint(open.back(), true, open); !status) {
          return status;
        }
      } else {
        return expected(lex_, token,
                        inEndSite ? "'}' closing the End Site" : "JOINT, End Site or '}'");
      }
    }
    return {};
  }

  // Reads a joint's name (unless an End Site), '{', OFFSET and CHANNELS; pushes it on `open`.
  Status openJoint(int parent, bool endSite, std::vector<int>& open) {
    BvhJoint joint;
    joint.parent = parent;
    joint.is_end_site = endSite;
    if (!endSite) {
      const std::string_view name = lex_.restOfLine();
      if (name.empty()) {
        return lex_.errorAt(name.data(), "expected a joint name");
      }
      const auto [it, inserted] = nameLines_.emplace(std::string(name), lex_.line());
      if (!inserted) {
        return lex_.errorAt(name.data(), "duplicate joint name '" + std::string(name) +
                                             "' (first used on line " + std::to_string(it->second) +
                                             ")");
      }
      joint.name = std::string(name);
    }
    if (const std::string_view token = lex_.nextToken(); token != "{") {
      return expected(lex_, token, "'{'");
    }
    if (const std::string_view token = lex_.nextToken(); token != "OFFSET") {
      return expected(lex_, token, "OFFSET");
    }
    for (int axis = 0; axis < 3; ++axis) {
      lex_.skipWhitespace();
      Result<double> value = lex_.number();
      if (!value) {
        return value.error();
      }
      joint.offset[axis] = *value;
    }
    if (!endSite) {
      if (Status status = readChannels(joint); !status) {
        return status;
      }
    }
    hierarchy_.joints.push_back(std::move(joint));
    open.push_back(static_cast<int>(hierarchy_.joints.size()) - 1);
    return {};
  }

  Status readChannels(BvhJoint& joint) {
    if (const std::string_view token = lex_.nextToken(); token != "CHANNELS") {
      return expected(lex_, token, "CHANNELS");
    }
    long long count = 0;
    if (!lex_.integer(count)) {
      return expected(lex_, lex_.peekToken(), "a channel count");
    }
    if (count > kMaxChannelsPerJoint) {
      return lex_.errorAt(lex_.position() - std::to_string(count).size(),
                          "expected a channel count from 0 to 6, found " + std::to_string(count));
    }
    joint.first_channel = hierarchy_.channel_count;
    for (long long i = 0; i < count; ++i) {
      const std::string_view token = lex_.nextToken();
      size_t kind = 0;
      while (kind < kChannelNames.size() && kChannelNames[kind] != token) {
        ++kind;
      }
      if (kind == kChannelNames.size()) {
        return expected(lex_, token,
                        "a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation "
                        "or Zrotation)");
      }
      joint.channels.push_back(static_cast<Channel>(kind));
    }
    hierarchy_.channel_count += static_cast<int>(count);
    return {};
  }

  BvhLexer& lex_;
  BvhHierarchy hierarchy_;
  std::unordered_map<std::string, int> nameLines_; // joint name -> line it was declared on
};

// Names every End Site "<parent>_end", adding a number when a joint already has that name.
void nameEndSites(std::vector<BvhJoint>& joints) {
  std::unordered_set<std::string> used;
  for (const BvhJoint& joint : joints) {
    if (!joint.name.empty()) {
      used.insert(joint.name);
    }
  }
  for (BvhJoint& joint : joints) {
    if (!joint.name.empty()) {
      continue;
    }
    const std::string base = joints[joint.parent].name + "_end";
    std::string name = base;
    for (int suffix = 2; used.count(name) != 0; ++suffix) {
      name = base + std::to_string(suffix);
    }
    used.insert(name);
    joint.name = std::move(name);
  }
}

struct UnitChoice {
  double scale = 1.0;
  std::string note;
};

// The rule described in bvh_reader.hpp.
UnitChoice chooseUnits(double height, const BvhReadOptions& options) {
  const std::string heightText = "skeleton height " + formatNumber(height) + " units";
  if (options.scale_to_metres) {
    const double scale = *options.scale_to_metres;
    return {scale, "scale " + formatNumber(scale) + " given by --bvh-scale (" + heightText + ", " +
                       formatNumber(height * scale) + " m)"};
  }
  constexpr double kMinHeightM = 0.8;
  constexpr double kMaxHeightM = 4.0;
  constexpr double kNominalHeightM = 1.7;
  struct Unit {
    const char* name;
    double scale;
  };
  for (const Unit unit :
       {Unit{"metres", 1.0}, Unit{"centimetres", 0.01}, Unit{"millimetres", 0.001}}) {
    const double metres = height * unit.scale;
    if (metres >= kMinHeightM && metres <= kMaxHeightM) {
      return {unit.scale,
              std::string(unit.name) + " detected (" + heightText + "); " +
                  (unit.scale == 1.0 ? "no scaling" : "scaling by " + formatNumber(unit.scale))};
    }
  }
  if (!(height > 0.0)) {
    return {1.0, "the rest skeleton has no extent; keeping the file's units as metres"};
  }
  const double scale = kNominalHeightM / height;
  return {scale, "units not recognised (" + heightText +
                     " is no plausible human in metres, centimetres or millimetres); scaling by " +
                     formatNumber(scale) + " to a nominal 1.7 m height"};
}

Skeleton buildSkeleton(const std::vector<BvhJoint>& joints) {
  Skeleton skeleton;
  for (const BvhJoint& joint : joints) {
    skeleton.add(joint.name, joint.parent, Transform{glm::vec3(joint.offset)});
  }
  return skeleton;
}

double fpsFromFrameTime(double frameTime) {
  const double fps = 1.0 / frameTime;
  const double nearest = std::round(fps);
  constexpr double kSnap = 1e-3;
  return (nearest > 0.0 && std::abs(fps - nearest) <= kSnap) ? nearest : fps;
}

// rotation turned by `degrees` about the X, Y or Z axis (0, 1, 2) as turned by rotation
// (intrinsic). The axis is a template argument so that each channel kind has its own product
// without choosing the axis quaternion per value; the arithmetic is glm's product unchanged.
template <int kAxis> glm::dquat turned(const glm::dquat& rotation, double degrees) {
  // Single precision trigonometry (2x faster, error ~1e-7) for values stored as floats.
  const float half = static_cast<float>(glm::radians(degrees) * 0.5);
  const double s = std::sin(half);
  const double c = std::cos(half);
  return rotation * glm::dquat(c, kAxis == 0 ? s : 0.0, kAxis == 1 ? s : 0.0, kAxis == 2 ? s : 0.0);
}

// One joint's local transform from its values in a frame line (in file units, then scaled).
Transform jointTransform(const BvhJoint& joint, const double* values, double scale) {
  glm::dvec3 translation = joint.offset;
  glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
  const double* mine = values + joint.first_channel;
  for (size_t i = 0; i < joint.channels.size(); ++i) {
    const double value = mine[i];
    const Channel channel = joint.channels[i];
    if (channel <= Channel::zPosition) {
      translation[static_cast<int>(channel)] = value;
    } else if (value == 0.0) {
      continue; // common in captures (fingers, unused axes): skip the trigonometry
    } else if (channel == Channel::xRotation) {
      rotation = turned<0>(rotation, value);
    } else if (channel == Channel::yRotation) {
      rotation = turned<1>(rotation, value);
    } else {
      rotation = turned<2>(rotation, value);
    }
  }
  Transform out;
  out.translation = glm::vec3(translation * scale);
  out.rotation = glm::quat(glm::normalize(rotation));
  return out;
}

struct MotionHeader {
  long long frame_count = 0;
  int frames_line = 0;
  double fps = 30.0;
  double frame_time_s = 1.0 / 30.0;
};

// "Frames: N" and "Frame Time: T", after MOTION. N must fit in the text that follows.
Result<MotionHeader> parseMotionHeader(BvhLexer& lex, const BvhHierarchy& hierarchy) {
  MotionHeader header;
  if (const std::string_view token = lex.nextToken(); token != "Frames:") {
    return expected(lex, token, "'Frames:'");
  }
  header.frames_line = lex.line();
  if (!lex.integer(header.frame_count)) {
    return expected(lex, lex.peekToken(), "a frame count");
  }
  const char* countEnd = lex.position();
  if (header.frame_count < 1) {
    return lex.errorAt(countEnd - 1, "expected a positive frame count, found 0");
  }
  // Every value takes at least one character and one separator.
  const auto values = static_cast<size_t>(hierarchy.channel_count);
  const size_t maxFrames = (lex.remaining() + 1) / 2 / values;
  if (static_cast<unsigned long long>(header.frame_count) > maxFrames) {
    return lex.errorAt(
        countEnd - std::to_string(header.frame_count).size(),
        "expected a frame count the file can hold: " + std::to_string(header.frame_count) +
            " frames of " + std::to_string(values) + " values do not fit in the " +
            std::to_string(lex.remaining()) + " bytes that follow");
  }
  const auto transforms =
      static_cast<unsigned long long>(header.frame_count) * hierarchy.joints.size();
  if (transforms > kMaxTransforms) {
    return lex.errorAt(countEnd - std::to_string(header.frame_count).size(),
                       "expected at most " + std::to_string(kMaxTransforms) +
                           " joint transforms in the clip, found " +
                           std::to_string(header.frame_count) + " frames of " +
                           std::to_string(hierarchy.joints.size()) + " joints");
  }
  if (const std::string_view token = lex.nextToken(); token != "Frame") {
    return expected(lex, token, "'Frame Time:'");
  }
  if (const std::string_view token = lex.nextToken(); token != "Time:") {
    return expected(lex, token, "'Time:' after 'Frame'");
  }
  lex.skipWhitespace();
  const char* timeStart = lex.position();
  Result<double> frameTime = lex.number();
  if (!frameTime) {
    return frameTime.error();
  }
  if (!(*frameTime > 0.0)) {
    return lex.errorAt(timeStart, "expected a positive frame time in seconds, found " +
                                      formatNumber(*frameTime));
  }
  if (*frameTime < kMinFrameTimeS || *frameTime > kMaxFrameTimeS) {
    return lex.errorAt(timeStart, "expected a frame time from " + formatNumber(kMinFrameTimeS) +
                                      " to " + formatNumber(kMaxFrameTimeS) + " s, found " +
                                      formatNumber(*frameTime));
  }
  header.frame_time_s = *frameTime;
  header.fps = fpsFromFrameTime(*frameTime);
  return header;
}

// True when a joint's values in this frame equal (bit for bit) those of the previous frame.
bool sameValues(const double* now, const double* before, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    if (std::bit_cast<std::uint64_t>(now[i]) != std::bit_cast<std::uint64_t>(before[i])) {
      return false;
    }
  }
  return true;
}

// Reads the frame lines into clip.frames: one line per frame, one value per channel. Rotations
// are made hemisphere-continuous as the frames are filled (Clip::makeHemisphereContinuous's rule,
// applied in the same order). A joint whose values repeat those of the previous frame (fingers,
// End Sites, unused joints) gets the previous frame's transform: jointTransform is a function of
// the values, and aligning q with a reference that is q or -q returns the reference.
// Every channel's first value and range, for the layout (io/bvh_layout.hpp).
struct ChannelStats {
  std::vector<double> first;
  std::vector<double> low;
  std::vector<double> high;
};

// stats receives every channel's first value and range.
Status parseFrames(BvhLexer& lex, const BvhHierarchy& hierarchy, const MotionHeader& header,
                   double scale, Clip& clip, ChannelStats& stats) {
  const std::vector<BvhJoint>& joints = hierarchy.joints;
  const auto channels = static_cast<size_t>(hierarchy.channel_count);
  const std::string declared = std::to_string(header.frame_count) +
                               " frames (the Frames: count on line " +
                               std::to_string(header.frames_line) + ")";
  std::vector<double> previous(channels);
  clip.frames.reserve(static_cast<size_t>(header.frame_count) * joints.size());
  long long frame = 0;
  while (true) {
    lex.skipWhitespace();
    if (lex.atEnd()) {
      break;
    }
    if (frame == header.frame_count) {
      return lex.error("expected " + declared + ", found more frame lines");
    }
    Result<BvhLexer::LineNumbers> line = lex.lineNumbers(channels);
    if (!line) {
      return line.error();
    }
    if (line->found != channels) {
      return lex.errorAt(line->first_extra != nullptr ? line->first_extra : lex.position(),
                         "expected " + std::to_string(channels) +
                             " values (one per channel) in frame " + std::to_string(frame) +
                             ", found " + std::to_string(line->found));
    }
    const double* values = line->values.data();
    for (const BvhJoint& joint : joints) {
      const double* mine = values + joint.first_channel;
      if (frame == 0) {
        clip.frames.push_back(jointTransform(joint, values, scale));
        continue;
      }
      const Transform& before = clip.frames[clip.frames.size() - joints.size()];
      if (sameValues(mine, previous.data() + joint.first_channel, joint.channels.size())) {
        clip.frames.push_back(before);
        continue;
      }
      Transform now = jointTransform(joint, values, scale);
      now.rotation = alignHemisphere(now.rotation, before.rotation);
      clip.frames.push_back(now);
    }
    std::copy(values, values + channels, previous.begin());
    if (frame == 0) {
      stats.first = stats.low = stats.high = previous;
    }
    for (size_t c = 0; c < channels; ++c) {
      stats.low[c] = std::min(stats.low[c], values[c]);
      stats.high[c] = std::max(stats.high[c], values[c]);
    }
    ++frame;
  }
  if (frame != header.frame_count) {
    return lex.error("expected " + declared + ", found " + std::to_string(frame));
  }
  return {};
}

// What a BVH writer needs to reproduce the file (io/bvh_layout.hpp).
std::shared_ptr<const BvhLayout> layoutOf(const BvhHierarchy& hierarchy, double scale,
                                          const ChannelStats& stats) {
  auto layout = std::make_shared<BvhLayout>();
  layout->scale_to_metres = scale;
  for (const BvhJoint& joint : hierarchy.joints) {
    layout->channels.push_back(joint.channels);
    layout->end_site.push_back(joint.is_end_site);
    std::vector<BvhLayout::AngleTrack>& angles = layout->angles_deg.emplace_back();
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      if (joint.channels[i] >= Channel::xRotation) {
        const size_t c = joint.first_channel + i;
        angles.push_back({stats.first[c], stats.low[c], stats.high[c]});
      }
    }
  }
  return layout;
}

} // namespace

Result<MotionFile> parseBvh(std::string_view text, const std::string& displayName,
                            const BvhReadOptions& options) {
  if (options.scale_to_metres &&
      (!std::isfinite(*options.scale_to_metres) || !(*options.scale_to_metres > 0.0))) {
    return Error{"--bvh-scale", "expected a positive finite scale, found " +
                                    formatNumber(*options.scale_to_metres)};
  }
  if (text.starts_with("\xEF\xBB\xBF")) { // a UTF-8 byte order mark, invisible in editors
    text.remove_prefix(3);
  }
  BvhLexer lex(text, displayName);
  Result<BvhHierarchy> hierarchy = HierarchyParser(lex).parse();
  if (!hierarchy) {
    return hierarchy.error();
  }
  nameEndSites(hierarchy->joints);
  Result<MotionHeader> header = parseMotionHeader(lex, *hierarchy);
  if (!header) {
    return header.error();
  }

  Clip clip;
  clip.name = std::filesystem::path(displayName).stem().string();
  clip.fps = header->fps;
  clip.skeleton = buildSkeleton(hierarchy->joints);
  const UnitChoice units = chooseUnits(restPoseExtent(clip.skeleton), options);
  for (Transform& rest : clip.skeleton.rest) {
    rest.translation *= static_cast<float>(units.scale);
  }
  ChannelStats stats;
  if (Status status = parseFrames(lex, *hierarchy, *header, units.scale, clip, stats); !status) {
    return status.error();
  }

  MotionFile file;
  file.path = displayName;
  file.format = MotionFormat::bvh;
  file.clips.push_back(std::move(clip));
  file.clip_names.emplace_back(); // BVH names no animation
  file.up_axis_declared = false;
  file.bvh = layoutOf(*hierarchy, units.scale, stats);
  file.notes.push_back(units.note);
  if (header->fps != 1.0 / header->frame_time_s) {
    file.notes.push_back("frame time " + formatNumber(header->frame_time_s, 7) + " s is " +
                         formatNumber(1.0 / header->frame_time_s, 7) + " fps; using " +
                         formatNumber(header->fps) + " fps");
  }
  return file;
}

Result<MotionFile> readBvh(const std::filesystem::path& path, const BvhReadOptions& options) {
  // At ~10 bytes per value, a clip at kMaxTransforms with six channels per joint is about the
  // motion file limit (1 GiB) of text.
  Result<FileBytes> file = readBoundedFile(path, kMaxMotionFileBytes, "a BVH file");
  if (!file) {
    return file.error();
  }
  return parseBvh(file->text(), path.string(), options);
}

} // namespace emotionize
