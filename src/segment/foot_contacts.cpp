#include "segment/foot_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "segment/signal_filter.hpp"

namespace emotionize {
namespace {

// The floor is level in the clip's own space (+Y up by the Clip's rules); the character frame's
// up leans with the posture, and over a few metres of walking a lean of a few degrees would
// tilt the floor by tens of centimetres.
const glm::vec3 kWorldUp{0.0F, 1.0F, 0.0F};

struct JointSignal {
  std::vector<float> height; // above the clip's own floor, metres
  std::vector<float> horizontal_speed;
};

float percentile5(std::vector<float> values) {
  const size_t index = values.size() / 20;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

std::vector<float> heights(const std::vector<glm::vec3>& track, const glm::vec3& up) {
  std::vector<float> out;
  out.reserve(track.size());
  for (const glm::vec3& p : track) {
    out.push_back(glm::dot(p, up));
  }
  return out;
}

// Heights and horizontal speeds of the roles' joints (one per side), relative to the lower of
// the two sides' floors; absent roles get no signal.
std::vector<JointSignal> signalsOf(const ModelTracks& tracks, const HumanoidMapping& mapping,
                                   std::initializer_list<Role> roles, double fps, double sigma) {
  std::vector<JointSignal> signals;
  float floor = 0.0F;
  bool first = true;
  for (const Role role : roles) {
    if (!mapping.has(role)) {
      signals.emplace_back();
      continue;
    }
    const std::vector<glm::vec3> track = gaussianSmooth(tracks.track(mapping.joint(role)), sigma);
    JointSignal signal;
    signal.height = heights(track, kWorldUp);
    for (glm::vec3 v : velocities(track, fps)) {
      v -= glm::dot(v, kWorldUp) * kWorldUp;
      signal.horizontal_speed.push_back(glm::length(v));
    }
    const float own_floor = percentile5(signal.height);
    floor = first ? own_floor : std::min(floor, own_floor);
    first = false;
    signals.push_back(std::move(signal));
  }
  for (JointSignal& signal : signals) {
    for (float& h : signal.height) {
      h -= floor;
    }
  }
  return signals;
}

// Per frame: is this joint planted (hysteresis between the plant and lift thresholds)?
void markPlanted(const JointSignal& signal, const ContactThresholds& t, std::vector<bool>& out) {
  bool planted = false;
  for (size_t k = 0; k < signal.height.size(); ++k) {
    const float h = signal.height[k];
    const float v = signal.horizontal_speed[k];
    if (planted) {
      planted = h <= t.lift_height_m && v <= t.lift_speed_mps;
    } else {
      planted = h < t.plant_height_m && v < t.plant_speed_mps;
    }
    if (planted) {
      out[k] = true;
    }
  }
}

void appendContacts(Side side, const std::vector<bool>& planted, int min_frames,
                    std::vector<FootContact>& out) {
  const int n = static_cast<int>(planted.size());
  int start = -1;
  for (int k = 0; k <= n; ++k) {
    const bool on = k < n && planted[k];
    if (on && start < 0) {
      start = k;
    } else if (!on && start >= 0) {
      if (k - start >= min_frames) {
        out.push_back({side, start, k - 1});
      }
      start = -1;
    }
  }
}

} // namespace

ContactThresholds contactThresholds(float height_m, double fps) {
  ContactThresholds t;
  t.smoothing_sigma_frames = fps / 60.0;
  t.plant_height_m = 0.03F * height_m;
  t.lift_height_m = 0.05F * height_m;
  t.plant_speed_mps = 0.3F * height_m;
  t.lift_speed_mps = 0.5F * height_m;
  t.min_contact_frames = std::max(2, static_cast<int>(std::lround(0.08 * fps)));
  return t;
}

std::vector<int> footContactJoints(const HumanoidMapping& mapping) {
  std::vector<int> joints;
  for (const Role role : {Role::leftFoot, Role::rightFoot, Role::leftToes, Role::rightToes}) {
    joints.push_back(mapping.joint(role));
  }
  return joints;
}

std::vector<FootContact> findFootContacts(const ModelTracks& tracks, const HumanoidMapping& mapping,
                                          double fps, const ContactThresholds& thresholds) {
  if (tracks.frame_count == 0) {
    return {};
  }
  const double sigma = thresholds.smoothing_sigma_frames;
  const std::vector<JointSignal> feet =
      signalsOf(tracks, mapping, {Role::leftFoot, Role::rightFoot}, fps, sigma);
  const std::vector<JointSignal> toes =
      signalsOf(tracks, mapping, {Role::leftToes, Role::rightToes}, fps, sigma);
  std::vector<FootContact> contacts;
  const Side sides[] = {Side::left, Side::right};
  for (size_t i = 0; i < 2; ++i) {
    std::vector<bool> planted(static_cast<size_t>(tracks.frame_count), false);
    for (const JointSignal* signal : {&feet[i], &toes[i]}) {
      if (!signal->height.empty()) {
        markPlanted(*signal, thresholds, planted);
      }
    }
    appendContacts(sides[i], planted, thresholds.min_contact_frames, contacts);
  }
  std::stable_sort(
      contacts.begin(), contacts.end(),
      [](const FootContact& a, const FootContact& b) { return a.start_frame < b.start_frame; });
  return contacts;
}

} // namespace emotionize
