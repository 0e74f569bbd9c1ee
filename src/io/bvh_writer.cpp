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
    layout.first_angles_deg.emplace_back();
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

// The angles (a, b, c) with R = R_i(a) R_j(b) R_k(c) for order (i, j, k), b in [-pi/2, pi/2].
Angles eulerAngles(const glm::dquat& q, const std::vector<int>& order) {
  const glm::dmat3 m = glm::mat3_cast(q);
  const auto at = [&](int row, int column) { return m[column][row]; }; // glm is column-major
  const int i = order[0];
  const int j = order[1];
  const int k = order[2];
  const double e = (j == (i + 1) % 3) ? 1.0 : -1.0; // even (XYZ, YZX, ZXY) or odd permutation
  const double b = std::atan2(e * at(i, k), std::hypot(at(i, i), at(i, j)));
  const double a = std::atan2(-e * at(j, k), at(k, k));
  const double c = std::atan2(-e * at(i, j), at(i, i));
  return {a, b, c};
}

double nearestTurn(double angle, double reference) {
  return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}

// Of the spellings of `angles` (itself and its twin, each angle +- whole turns), the nearest to
// `reference`.
Angles nearestSpelling(const Angles& angles, const Angles& reference) {
  const Angles twin = {angles[0] + std::numbers::pi, std::numbers::pi - angles[1],
                       angles[2] + std::numbers::pi};
  Angles best{};
  double bestDistance = INFINITY;
  for (const Angles& candidate : {angles, twin}) {
    Angles shifted{};
    double distance = 0.0;
    for (int n = 0; n < 3; ++n) {
      shifted[n] = nearestTurn(candidate[n], reference[n]);
      distance += (shifted[n] - reference[n]) * (shifted[n] - reference[n]);
    }
    if (distance < bestDistance) {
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

  // The reference each joint's first frame is spelled near: the layout's first-frame angles.
  Angles firstReference(int joint) const {
    Angles reference{0.0, 0.0, 0.0};
    const std::vector<double>& first = layout_.first_angles_deg[joint];
    std::size_t n = 0;
    for (const BvhChannel channel : layout_.channels[joint]) {
      if (isRotation(channel) && n < first.size()) {
        const auto slot = std::find(orders_[joint].begin(), orders_[joint].end(), axisOf(channel));
        reference[slot - orders_[joint].begin()] = first[n++] * std::numbers::pi / 180.0;
      }
    }
    return reference;
  }

  void writeFrames() {
    const Skeleton& skeleton = clip_.skeleton;
    std::vector<Angles> previous(skeleton.size());
    for (int joint = 0; joint < skeleton.size(); ++joint) {
      previous[joint] = firstReference(joint);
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
        previous[joint] =
            nearestSpelling(eulerAngles(glm::dquat(local.rotation), order), previous[joint]);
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
      used.first_angles_deg.size() != used.channels.size()) {
    return Error{clip.name, "has " + std::to_string(clip.jointCount()) +
                                " joints, but the BVH layout describes " +
                                std::to_string(used.channels.size())};
  }
  return BvhText(clip, used).encode();
}

} // namespace emotionize
