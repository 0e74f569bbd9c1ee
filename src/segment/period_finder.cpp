#include "segment/period_finder.hpp"

#include <algorithm>
#include <cmath>

#include "segment/signal_filter.hpp"

namespace emotionize {
namespace {

// Where a boundary candidate came from, in order of trust: earlier kinds win when two
// candidates are closer than the minimum period.
enum class Evidence { hold_edge, reversal, speed_minimum };

struct Candidate {
  int frame;
  Evidence evidence;
};

struct Stretch {
  int first;
  int last;
};

// Runs of at least `min_frames` frames whose speed stays below `limit`.
std::vector<Stretch> stillRuns(const std::vector<float>& speed, float limit, int min_frames) {
  std::vector<Stretch> runs;
  const int n = static_cast<int>(speed.size());
  int start = -1;
  for (int k = 0; k <= n; ++k) {
    const bool still = k < n && speed[k] < limit;
    if (still && start < 0) {
      start = k;
    } else if (!still && start >= 0) {
      if (k - start >= min_frames) {
        runs.push_back({start, k - 1});
      }
      start = -1;
    }
  }
  return runs;
}

// The direction of largest variance of positions[first..last] (power iteration on the
// covariance, started from `guess` so consecutive windows keep a consistent sign); `guess` when
// the points do not move.
glm::vec3 principalDirection(const std::vector<glm::vec3>& positions, int first, int last,
                             const glm::vec3& guess) {
  glm::dvec3 mean{0.0};
  for (int k = first; k <= last; ++k) {
    mean += glm::dvec3(positions[k]);
  }
  mean /= static_cast<double>(last - first + 1);
  glm::dmat3 covariance{0.0};
  for (int k = first; k <= last; ++k) {
    const glm::dvec3 d = glm::dvec3(positions[k]) - mean;
    covariance += glm::outerProduct(d, d);
  }
  if (covariance[0][0] + covariance[1][1] + covariance[2][2] < 1e-12) {
    return guess;
  }
  // Power iteration converges from any start not orthogonal to the answer; nudging the guess
  // towards every axis rules that out.
  glm::dvec3 direction = glm::dvec3(guess) + glm::dvec3(1e-3, 2e-3, 3e-3);
  for (int iteration = 0; iteration < 32; ++iteration) {
    const glm::dvec3 next = covariance * direction;
    const double length = glm::length(next);
    if (length < 1e-15) {
      return guess;
    }
    direction = next / length;
  }
  return glm::vec3(direction);
}

// Extremes of the motion along its local principal direction (over a window of +-`half_window`
// frames), each confirmed once the motion has come back by `amplitude` (a zig-zag with
// hysteresis). Following the local direction keeps a side-to-side wave's small up-and-down arcs
// from counting as reversals, even when the clip also raises and lowers the arm.
void addReversals(const EffectorMotion& motion, Stretch stretch, int half_window, float amplitude,
                  std::vector<Candidate>& out) {
  const int n = static_cast<int>(motion.position.size());
  std::vector<float> coordinate(static_cast<size_t>(stretch.last - stretch.first + 1), 0.0F);
  glm::vec3 direction{1.0F, 0.0F, 0.0F};
  for (int k = stretch.first + 1; k <= stretch.last; ++k) {
    direction = principalDirection(motion.position, std::max(0, k - half_window),
                                   std::min(n - 1, k + half_window), direction);
    const size_t i = static_cast<size_t>(k - stretch.first);
    coordinate[i] =
        coordinate[i - 1] + glm::dot(motion.position[k] - motion.position[k - 1], direction);
  }
  auto projection = [&](int k) { return coordinate[static_cast<size_t>(k - stretch.first)]; };
  int high = stretch.first;
  int low = stretch.first;
  int trend = 0; // +1 while tracking a maximum, -1 while tracking a minimum
  for (int k = stretch.first + 1; k <= stretch.last; ++k) {
    const float value = projection(k);
    if (trend == 0) {
      high = value > projection(high) ? k : high;
      low = value < projection(low) ? k : low;
      if (projection(high) - projection(low) >= amplitude) {
        trend = high > low ? 1 : -1;
      }
    } else if (trend > 0) {
      if (value > projection(high)) {
        high = k;
      } else if (projection(high) - value >= amplitude) {
        out.push_back({high, Evidence::reversal});
        trend = -1;
        low = k;
      }
    } else {
      if (value < projection(low)) {
        low = k;
      } else if (value - projection(low) >= amplitude) {
        out.push_back({low, Evidence::reversal});
        trend = 1;
        high = k;
      }
    }
  }
}

// Local speed minima well below the peaks on both sides (within `window` frames).
void addSpeedMinima(const EffectorMotion& motion, Stretch stretch, int window, float hold_speed,
                    std::vector<Candidate>& out) {
  const std::vector<float>& speed = motion.speed;
  for (int k = stretch.first + 1; k < stretch.last; ++k) {
    if (speed[k] > speed[k - 1] || speed[k] > speed[k + 1]) {
      continue;
    }
    const auto peak = [&](int from, int to) {
      return *std::max_element(speed.begin() + from, speed.begin() + to + 1);
    };
    const float left = peak(std::max(stretch.first, k - window), k);
    const float right = peak(k, std::min(stretch.last, k + window));
    const float lower = std::min(left, right);
    if (lower > hold_speed && speed[k] < 0.4F * lower) {
      out.push_back({k, Evidence::speed_minimum});
    }
  }
}

} // namespace

PeriodThresholds periodThresholds(float height_m, double fps) {
  PeriodThresholds t;
  t.smoothing_sigma_frames = fps / 15.0;
  t.hold_speed_mps = 0.08F * height_m;
  t.reversal_amplitude_m = 0.03F * height_m;
  t.min_period_frames = std::max(2, static_cast<int>(std::lround(0.15 * fps)));
  t.min_hold_frames = std::max(3, static_cast<int>(std::lround(0.3 * fps)));
  t.direction_window_frames = std::max(3, static_cast<int>(std::lround(0.5 * fps)));
  return t;
}

EffectorMotion effectorMotion(std::span<const glm::vec3> position,
                              std::span<const glm::vec3> centre, double fps,
                              const PeriodThresholds& thresholds) {
  EffectorMotion motion;
  motion.position = gaussianSmooth(position, thresholds.smoothing_sigma_frames);
  motion.centre = gaussianSmooth(centre, thresholds.smoothing_sigma_frames);
  motion.velocity = velocities(motion.position, fps);
  motion.speed = magnitudes(motion.velocity);
  return motion;
}

std::vector<int> findBoundaries(const EffectorMotion& motion, const PeriodThresholds& thresholds) {
  const int last = static_cast<int>(motion.position.size()) - 1;
  if (last < 1) {
    return {};
  }
  std::vector<Candidate> candidates;
  std::vector<Stretch> moving;
  int next_moving = 0;
  for (const Stretch& hold :
       stillRuns(motion.speed, thresholds.hold_speed_mps, thresholds.min_hold_frames)) {
    candidates.push_back({hold.first, Evidence::hold_edge});
    candidates.push_back({hold.last, Evidence::hold_edge});
    if (hold.first > next_moving) {
      moving.push_back({next_moving, hold.first});
    }
    next_moving = hold.last;
  }
  if (next_moving < last) {
    moving.push_back({next_moving, last});
  }
  const int window = thresholds.direction_window_frames;
  for (const Stretch& stretch : moving) {
    addReversals(motion, stretch, window, thresholds.reversal_amplitude_m, candidates);
    addSpeedMinima(motion, stretch, window, thresholds.hold_speed_mps, candidates);
  }

  // Accept candidates by trust, then in time order, keeping the minimum period length.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.evidence < b.evidence; });
  std::vector<int> accepted;
  const int gap = thresholds.min_period_frames;
  for (const Candidate& candidate : candidates) {
    const int f = candidate.frame;
    if (f < gap || f > last - gap) {
      continue;
    }
    const bool crowded = std::any_of(accepted.begin(), accepted.end(),
                                     [&](int other) { return std::abs(other - f) < gap; });
    if (!crowded) {
      accepted.push_back(f);
    }
  }
  std::sort(accepted.begin(), accepted.end());
  return accepted;
}

std::vector<Period> periodsFromBoundaries(const std::vector<int>& boundaries,
                                          const EffectorMotion& motion,
                                          const PeriodThresholds& thresholds) {
  const int last = std::max(0, static_cast<int>(motion.position.size()) - 1);
  std::vector<int> edges{0};
  for (const int b : boundaries) {
    if (b > edges.back() && b < last) {
      edges.push_back(b);
    }
  }
  edges.push_back(last);
  std::vector<Period> periods;
  if (motion.position.empty()) {
    periods.push_back(Period{});
    return periods;
  }
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    Period period;
    period.start_frame = edges[i];
    period.end_frame = edges[i + 1];
    float path = 0.0F;
    float peak = 0.0F;
    float speed_sum = 0.0F;
    for (int k = period.start_frame; k <= period.end_frame; ++k) {
      peak = std::max(peak, motion.speed[k]);
      speed_sum += motion.speed[k];
      if (k < period.end_frame) {
        path += glm::length(motion.position[k + 1] - motion.position[k]);
      }
    }
    period.peak_speed_mps = peak;
    period.path_length_m = path;
    const float mean_speed =
        speed_sum / static_cast<float>(period.end_frame - period.start_frame + 1);
    if (period.end_frame == period.start_frame || mean_speed < thresholds.hold_speed_mps) {
      period.category = PeriodCategory::hold;
    } else {
      const auto distance = [&](int k) {
        return glm::length(motion.position[k] - motion.centre[k]);
      };
      period.category = distance(period.end_frame) >= distance(period.start_frame)
                            ? PeriodCategory::outgoing
                            : PeriodCategory::incoming;
    }
    periods.push_back(period);
  }
  return periods;
}

} // namespace emotionize
