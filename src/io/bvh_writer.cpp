#include "io/bvh_writer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace emotionize {
namespace {

constexpr double kMovedTranslation_m = 1e-6;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

bool isRotation(BvhChannel channel) {
  return channel >= BvhChannel::xRotation;
}
int axisOf(BvhChannel channel) {
  return static_cast<int>(channel) % 3;
}

// The layout a glTF skeleton is written with (see the header).
BvhLayout derivedLayout(const Clip& clip) {
  BvhLayout layout;
  const Skeleton& skeleton = clip.skeleton;
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    bool moves = skeleton.parents[joint] < 0;
    for (int k = 0; k < clip.frameCount() && !moves; ++k) {
      const glm::vec3 d = clip.local(k, joint).translation - skeleton.rest[joint].translation;
      moves = glm::length(glm::dvec3(d)) > kMovedTranslation_m;
    }
    std::vector<BvhChannel> channels;
    if (moves) {
      channels = {BvhChannel::xPosition, BvhChannel::yPosition, BvhChannel::zPosition};
    }
    channels.insert(channels.end(),
                    {BvhChannel::zRotation, BvhChannel::yRotation, BvhChannel::xRotation});
    layout.channels.push_back(std::move(channels));
    layout.end_site.push_back(false);
    layout.angles_deg.emplace_back();
  }
  return layout;
}

// The rotation axes of a joint's channels followed by the axes they leave out: the order its
// rotation is decomposed in. Empty when an axis repeats.
std::vector<int> decompositionOrder(const std::vector<BvhChannel>& channels) {
  std::vector<int> order;
  for (const BvhChannel channel : channels) {
    if (isRotation(channel)) {
      if (std::find(order.begin(), order.end(), axisOf(channel)) != order.end()) {
        return {};
      }
      order.push_back(axisOf(channel));
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (std::find(order.begin(), order.end(), axis) == order.end()) {
      order.push_back(axis);
    }
  }
  return order;
}

using Angles = std::array<double, 3>; // radians, in decomposition order

// Below this cos(b) the rotation is in gimbal lock: only a combination of a and c is defined.
constexpr double kGimbalCosine = 1e-4;

glm::dquat axisTurn(int axis, double angle) {
  glm::dvec3 unit(0.0);
  unit[axis] = 1.0;
  return glm::angleAxis(angle, unit);
}

// The angles (a, b, c) with R = R_i(a) R_j(b) R_k(c) for order (i, j, k), b in [-pi/2, pi/2].
// In gimbal lock c is 0 (as exporters write it) and a takes the whole turn.
Angles eulerAngles(const glm::dquat& q, const std::vector<int>& order) {
  const glm::dmat3 m = glm::mat3_cast(q);
  const auto at = [&](int row, int column) { return m[column][row]; }; // glm is column-major
  const int i = order[0];
  const int j = order[1];
  const int k = order[2];
  const double e = (j == (i + 1) % 3) ? 1.0 : -1.0; // even (XYZ, YZX, ZXY) or odd permutation
  const double cosB = std::hypot(at(i, i), at(i, j));
  const double b = std::atan2(e * at(i, k), cosB);
  if (cosB > kGimbalCosine) {
    return {std::atan2(-e * at(j, k), at(k, k)), b, std::atan2(-e * at(i, j), at(i, i))};
  }
  const double c = 0.0;
  const glm::dquat first = q * glm::inverse(axisTurn(k, c)) * glm::inverse(axisTurn(j, b));
  const double component = i == 0 ? first.x : i == 1 ? first.y : first.z;
  return {2.0 * std::atan2(component, first.w), b, c};
}

// A channel's range in the file (radians, widened by kRangeSlack), where it has one.
struct Range {
  double low = -INFINITY;
  double high = INFINITY;
  [[nodiscard]] bool holds(double angle) const { return angle >= low && angle <= high; }
};
using Ranges = std::array<Range, 3>; // in decomposition order
constexpr double kRangeSlack = 1e-6;

// angle + whole turns: the value nearest `reference` that `range` holds, or the nearest one.
double spelled(double angle, double reference, const Range& range) {
  const double nearest = angle + kTwoPi * std::round((reference - angle) / kTwoPi);
  if (range.holds(nearest) || !std::isfinite(range.low) || !std::isfinite(range.high)) {
    return nearest;
  }
  double best = nearest;
  double bestDistance = INFINITY;
  for (double turn = std::ceil((range.low - angle) / kTwoPi); angle + kTwoPi * turn <= range.high;
       turn += 1.0) {
    const double candidate = angle + kTwoPi * turn;
    if (std::abs(candidate - reference) < bestDistance) {
      best = candidate;
      bestDistance = std::abs(candidate - reference);
    }
  }
  return best;
}

// Of the spellings of `angles` (itself and its twin, each angle +- whole turns), the one whose
// angles lie in their channels' ranges, nearest to `reference` (the previous frame's).
Angles nearestSpelling(const Angles& angles, const Angles& reference, const Ranges& ranges) {
  const Angles twin = {angles[0] + std::numbers::pi, std::numbers::pi - angles[1],
                       angles[2] + std::numbers::pi};
  Angles best{};
  int bestOutside = 4;
  double bestDistance = INFINITY;
  for (const Angles& candidate : {angles, twin}) {
    Angles shifted{};
    int outside = 0;
    double distance = 0.0;
    for (int n = 0; n < 3; ++n) {
      shifted[n] = spelled(candidate[n], reference[n], ranges[n]);
      outside += ranges[n].holds(shifted[n]) ? 0 : 1;
      distance += (shifted[n] - reference[n]) * (shifted[n] - reference[n]);
    }
    if (outside < bestOutside || (outside == bestOutside && distance < bestDistance)) {
      bestOutside = outside;
      bestDistance = distance;
      best = shifted;
    }
  }
  return best;
}

void appendNumber(std::string& out, double value) {
  std::array<char, 64> text{};
  auto [end, error] =
      std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed, 6);
  if (error != std::errc{}) {
    out += "0";
    return;
  }
  char* last = end;
  while (last > text.data() && last[-1] == '0') {
    --last;
  }
  if (last > text.data() && last[-1] == '.') {
    --last;
  }
  std::string number(text.data(), last);
  out += (number == "-0" || number.empty()) ? "0" : number;
}

// A joint name on one line: control characters (a glTF name may hold any) become '_'.
std::string lineSafe(const std::string& name) {
  std::string out = name;
  std::replace_if(
      out.begin(), out.end(), [](unsigned char c) { return c < 0x20; }, '_');
  return out;
}

// Each joint's parents' accumulated scale (x component) in one pose.
std::vector<double> parentScales(const Skeleton& skeleton, const Transform* pose,
                                 std::size_t stride) {
  std::vector<double> world(skeleton.size(), 1.0);
  std::vector<double> parentScale(skeleton.size(), 1.0);
  for (int joint = 0; joint < skeleton.size(); ++joint) {
    const int parent = skeleton.parents[joint];
    parentScale[joint] = parent < 0 ? 1.0 : world[parent];
    world[joint] = parentScale[joint] * pose[joint * stride].scale.x;
  }
  return parentScale;
}

class BvhText {
public:
  BvhText(const Clip& clip, const BvhLayout& layout) : clip_(clip), layout_(layout) {}

  Result<std::vector<unsigned char>> encode() {
    const Skeleton& skeleton = clip_.skeleton;
    for (int joint = 0; joint < skeleton.size(); ++joint) {
      orders_.push_back(decompositionOrder(layout_.channels[joint]));
      if (orders_.back().empty()) {
        return Error{clip_.name, "joint '" + skeleton.names[joint] +
                                     "' has rotation channels that repeat an axis; BVH output "
                                     "needs each axis at most once"};
      }
    }
    text_ = "HIERARCHY\n";
    const std::vector<double> restScale = parentScales(skeleton, skeleton.rest.data(), 1);
    for (int joint = 0; joint < skeleton.size(); ++joint) {
      if (skeleton.parents[joint] < 0) {
        writeJoint(joint, 0, restScale);
      }
    }
    // Nine significant digits, so a reader recovers the frame rate (120 fps from 0.00833333333).
    std::array<char, 32> frameTime{};
    char* end = std::to_chars(frameTime.data(), frameTime.data() + frameTime.size(),
                              1.0 / clip_.fps, std::chars_format::general, 9)
                    .ptr;
    text_ += "MOTION\nFrames: " + std::to_string(clip_.frameCount()) + "\nFrame Time: " +
             std::string(frameTime.data(), static_cast<std::size_t>(end - frameTime.data())) + "\n";
    writeFrames();
    return std::vector<unsigned char>(text_.begin(), text_.end());
  }

private:
  void indent(int depth) { text_.append(static_cast<std::size_t>(depth), '\t'); }

  void writeJoint(int joint, int depth, const std::vector<double>& restScale) {
    const Skeleton& skeleton = clip_.skeleton;
    const bool endSite = layout_.end_site[joint];
    indent(depth);
    text_ += endSite ? "End Site" : (skeleton.parents[joint] < 0 ? "ROOT " : "JOINT ");
    if (!endSite) {
      text_ += lineSafe(skeleton.names[joint]);
    }
    text_ += "\n";
    indent(depth);
    text_ += "{\n";
    indent(depth + 1);
    text_ += "OFFSET";
    const glm::dvec3 offset =
        glm::dvec3(skeleton.rest[joint].translation) * restScale[joint] / layout_.scale_to_metres;
    for (int axis = 0; axis < 3; ++axis) {
      text_ += " ";
      appendNumber(text_, offset[axis]);
    }
    text_ += "\n";
    if (!endSite) {
      indent(depth + 1);
      text_ += "CHANNELS " + std::to_string(layout_.channels[joint].size());
      for (const BvhChannel channel : layout_.channels[joint]) {
        text_ += " ";
        text_ += kBvhChannelNames[static_cast<int>(channel)];
      }
      text_ += "\n";
      order_.push_back(joint);
    }
    for (const int child : skeleton.children(joint)) {
      writeJoint(child, depth + 1, restScale);
    }
    indent(depth);
    text_ += "}\n";
  }

  // Where each rotation channel of the joint sits in its decomposition order.
  template <class Visit> void forEachAngle(int joint, Visit visit) const {
    const std::vector<BvhLayout::AngleTrack>& tracks = layout_.angles_deg[joint];
    std::size_t n = 0;
    for (const BvhChannel channel : layout_.channels[joint]) {
      if (isRotation(channel) && n < tracks.size()) {
        const auto slot = std::find(orders_[joint].begin(), orders_[joint].end(), axisOf(channel));
        visit(static_cast<std::size_t>(slot - orders_[joint].begin()), tracks[n++]);
      }
    }
  }

  // The reference the joint's first frame is spelled near: the file's first-frame angles.
  Angles firstReference(int joint) const {
    Angles reference{0.0, 0.0, 0.0};
    forEachAngle(joint, [&](std::size_t slot, const BvhLayout::AngleTrack& track) {
      reference[slot] = track.first * std::numbers::pi / 180.0;
    });
    return reference;
  }

  Ranges rangesOf(int joint) const {
    Ranges ranges{};
    forEachAngle(joint, [&](std::size_t slot, const BvhLayout::AngleTrack& track) {
      ranges[slot] = {track.low * std::numbers::pi / 180.0 - kRangeSlack,
                      track.high * std::numbers::pi / 180.0 + kRangeSlack};
    });
    return ranges;
  }

  void writeFrames() {
    const Skeleton& skeleton = clip_.skeleton;
    std::vector<Angles> previous(skeleton.size());
    std::vector<Ranges> ranges(skeleton.size());
    for (int joint = 0; joint < skeleton.size(); ++joint) {
      previous[joint] = firstReference(joint);
      ranges[joint] = rangesOf(joint);
    }
    const auto joints = static_cast<std::size_t>(clip_.jointCount());
    for (int k = 0; k < clip_.frameCount(); ++k) {
      const std::vector<double> scale = parentScales(skeleton, &clip_.local(k, 0), 1);
      bool first = true;
      for (const int joint : order_) {
        const Transform& local = clip_.frames[k * joints + joint];
        const glm::dvec3 position =
            glm::dvec3(local.translation) * scale[joint] / layout_.scale_to_metres;
        const std::vector<int>& order = orders_[joint];
        previous[joint] = nearestSpelling(eulerAngles(glm::dquat(local.rotation), order),
                                          previous[joint], ranges[joint]);
        for (const BvhChannel channel : layout_.channels[joint]) {
          if (!first) {
            text_ += ' ';
          }
          first = false;
          if (!isRotation(channel)) {
            appendNumber(text_, position[axisOf(channel)]);
            continue;
          }
          const auto slot = std::find(order.begin(), order.end(), axisOf(channel)) - order.begin();
          appendNumber(text_, previous[joint][slot] * 180.0 / std::numbers::pi);
        }
      }
      text_ += "\n";
    }
  }

  const Clip& clip_;
  const BvhLayout& layout_;
  std::vector<std::vector<int>> orders_; // per joint: decompositionOrder
  std::vector<int> order_;               // joints with channels, in the text's order
  std::string text_;
};

} // namespace

Result<std::vector<unsigned char>> encodeBvh(const Clip& clip, const BvhLayout* layout) {
  if (clip.frameCount() == 0) {
    return Error{clip.name, "has no frames; a BVH file needs at least one"};
  }
  if (auto problem = clip.validate()) {
    return Error{clip.name, *problem};
  }
  const BvhLayout derived = layout == nullptr ? derivedLayout(clip) : BvhLayout{};
  const BvhLayout& used = layout == nullptr ? derived : *layout;
  if (used.channels.size() != static_cast<std::size_t>(clip.jointCount()) ||
      used.end_site.size() != used.channels.size() ||
      used.angles_deg.size() != used.channels.size()) {
    return Error{clip.name, "has " + std::to_string(clip.jointCount()) +
                                " joints, but the BVH layout describes " +
                                std::to_string(used.channels.size())};
  }
  return BvhText(clip, used).encode();
}

} // namespace emotionize
