#include "io/gltf_sampler.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "io/gltf_validate.hpp"

namespace emotionize {
namespace {

using Value = std::array<float, 4>;

// Part `part` of key `key` (CUBICSPLINE stores in-tangent, value, out-tangent per key).
Value element(const SamplerTrack& track, std::size_t key, int part) {
  const std::size_t perKey = track.interpolation == Interpolation::cubicSpline ? 3 : 1;
  const std::size_t index = key * perKey + (perKey == 3 ? static_cast<std::size_t>(part) : 0);
  Value v{0.0F, 0.0F, 0.0F, 0.0F};
  std::copy_n(track.output.element(index), track.output.components, v.begin());
  return v;
}

constexpr int kInTangent = 0;
constexpr int kValue = 1;
constexpr int kOutTangent = 2;

// The keys around t and the fraction between them; k1 == k0 when t is outside the keys.
struct Bracket {
  std::size_t k0 = 0;
  std::size_t k1 = 0;
  float s = 0.0F;
  float interval = 0.0F;
};

Bracket bracket(const std::vector<float>& times, double t) {
  const std::size_t last = times.size() - 1;
  if (t <= times.front()) {
    return {};
  }
  if (t >= times.back()) {
    return {last, last, 0.0F, 0.0F};
  }
  const auto upper =
      std::upper_bound(times.begin(), times.end(), t, [](double x, float key) { return x < key; });
  const auto k1 = static_cast<std::size_t>(upper - times.begin());
  const std::size_t k0 = k1 - 1;
  const double interval = static_cast<double>(times[k1]) - times[k0];
  return {k0, k1, static_cast<float>((t - times[k0]) / interval), static_cast<float>(interval)};
}

Value hermite(const SamplerTrack& track, const Bracket& b) {
  const float s = b.s;
  const float s2 = s * s;
  const float s3 = s2 * s;
  const Value v0 = element(track, b.k0, kValue);
  const Value out0 = element(track, b.k0, kOutTangent);
  const Value v1 = element(track, b.k1, kValue);
  const Value in1 = element(track, b.k1, kInTangent);
  Value p{};
  for (std::size_t c = 0; c < p.size(); ++c) {
    p[c] = (2.0F * s3 - 3.0F * s2 + 1.0F) * v0[c] + (s3 - 2.0F * s2 + s) * b.interval * out0[c] +
           (-2.0F * s3 + 3.0F * s2) * v1[c] + (s3 - s2) * b.interval * in1[c];
  }
  return p;
}

std::string seconds(float t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g s", static_cast<double>(t));
  return text;
}

} // namespace

Result<SamplerTrack> loadSamplerTrack(const tinygltf::Model& model, int animation, int sampler,
                                      const std::string& file) {
  const tinygltf::AnimationSampler& s = model.animations[animation].samplers[sampler];
  const std::string path =
      "animations[" + std::to_string(animation) + "].samplers[" + std::to_string(sampler) + "]";
  SamplerTrack track;
  track.interpolation = s.interpolation == "STEP"          ? Interpolation::step
                        : s.interpolation == "CUBICSPLINE" ? Interpolation::cubicSpline
                                                           : Interpolation::linear;
  Result<AccessorFloats> input = readAccessorFloats(model, s.input, file + ": " + path + ".input");
  if (!input) {
    return input.error();
  }
  track.times = std::move(input->values);
  for (std::size_t k = 0; k < track.times.size(); ++k) {
    const float t = track.times[k];
    if (!std::isfinite(t)) {
      return gltfError(file, path + ".input", "key " + std::to_string(k) + " is not finite");
    }
    if (k > 0 && !(t > track.times[k - 1])) {
      return gltfError(file, path + ".input",
                       "key " + std::to_string(k) + " at " + seconds(t) + " is not after key " +
                           std::to_string(k - 1) + " at " + seconds(track.times[k - 1]) +
                           "; times must increase");
    }
  }
  Result<AccessorFloats> output =
      readAccessorFloats(model, s.output, file + ": " + path + ".output");
  if (!output) {
    return output.error();
  }
  track.output = std::move(*output);
  for (std::size_t i = 0; i < track.output.values.size(); ++i) {
    if (!std::isfinite(track.output.values[i])) {
      const auto components = static_cast<std::size_t>(track.output.components);
      return gltfError(file, path + ".output",
                       "element " + std::to_string(i / components) + " is not finite");
    }
  }
  return track;
}

glm::vec3 sampleVec3(const SamplerTrack& track, double t) {
  const Bracket b = bracket(track.times, t);
  Value v{};
  if (b.k0 == b.k1 || track.interpolation == Interpolation::step) {
    v = element(track, b.k0, kValue);
  } else if (track.interpolation == Interpolation::linear) {
    const Value a = element(track, b.k0, kValue);
    const Value c = element(track, b.k1, kValue);
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = a[i] + (c[i] - a[i]) * b.s;
    }
  } else {
    v = hermite(track, b);
  }
  return {v[0], v[1], v[2]};
}

glm::quat sampleRotation(const SamplerTrack& track, double t) {
  const Bracket b = bracket(track.times, t);
  if (b.k0 == b.k1 || track.interpolation == Interpolation::step) {
    return glm::normalize(quatFromXyzw(element(track, b.k0, kValue)));
  }
  if (track.interpolation == Interpolation::linear) {
    const glm::quat q0 = glm::normalize(quatFromXyzw(element(track, b.k0, kValue)));
    const glm::quat q1 = glm::normalize(quatFromXyzw(element(track, b.k1, kValue)));
    return glm::normalize(glm::slerp(q0, alignHemisphere(q1, q0), b.s));
  }
  return glm::normalize(quatFromXyzw(hermite(track, b)));
}

} // namespace emotionize
