#include "modify/period_pivot.hpp"

#include <algorithm>
#include <cmath>

namespace emotionize {
namespace {

// Each side of a boundary, the cross-fade covers this share of the shorter period.
constexpr double kFadeShare = 0.1;

float smoothstep(double t) {
  const double c = std::clamp(t, 0.0, 1.0);
  return static_cast<float>(c * c * (3.0 - 2.0 * c));
}

// Cross-fades from period `a` into `b` around `boundary` (a frame, possibly outside the clip
// for the loop seam), over half-width `half` frames.
void fade(std::vector<PivotBlend>& blend, int a, int b, double boundary, double half) {
  if (half <= 0.0) {
    return;
  }
  const int frameCount = static_cast<int>(blend.size());
  const int first = std::max(0, static_cast<int>(std::ceil(boundary - half)));
  const int last = std::min(frameCount - 1, static_cast<int>(std::floor(boundary + half)));
  for (int k = first; k <= last; ++k) {
    if (std::abs(k - boundary) < half) {
      blend[k] = {a, b, smoothstep((k - boundary + half) / (2.0 * half))};
    }
  }
}

} // namespace

std::vector<PivotBlend> periodPivotBlend(const std::vector<Period>& periods, int frameCount,
                                         bool loop) {
  std::vector<PivotBlend> blend(static_cast<size_t>(std::max(frameCount, 0)));
  const int count = static_cast<int>(periods.size());
  for (int i = 0; i < count; ++i) {
    const int end = std::min(periods[i].end_frame, frameCount - 1);
    for (int k = std::max(periods[i].start_frame, 0); k <= end; ++k) {
      blend[k] = {i, i, 0.0F};
    }
  }
  const auto length = [&](int i) {
    return static_cast<double>(periods[i].end_frame - periods[i].start_frame);
  };
  for (int i = 0; i + 1 < count; ++i) {
    fade(blend, i, i + 1, periods[i].end_frame, kFadeShare * std::min(length(i), length(i + 1)));
  }
  if (loop && count > 1) {
    const double half = kFadeShare * std::min(length(count - 1), length(0));
    fade(blend, count - 1, 0, 0.0, half);
    fade(blend, count - 1, 0, frameCount - 1, half);
  }
  return blend;
}

bool isLoop(const Clip& clip) {
  const int last = clip.frameCount() - 1;
  if (last < 1) {
    return false;
  }
  const float maxAngle = glm::radians(1.0F);
  for (int j = 0; j < clip.jointCount(); ++j) {
    const Transform& a = clip.local(0, j);
    const Transform& b = clip.local(last, j);
    if (angleBetween(a.rotation, b.rotation) > maxAngle) {
      return false;
    }
    if (clip.skeleton.parents[j] >= 0 && glm::distance(a.translation, b.translation) > 1e-3F) {
      return false;
    }
  }
  return true;
}

} // namespace emotionize
