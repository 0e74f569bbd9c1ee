#pragma once
// Smoothing and differentiation of per-frame signals, shared by the period and contact finders.
//
// Signals are sampled once per frame of a clip (uniform, `fps` samples per second). Edges are
// handled by clamping (the first and last sample are repeated), so a smoothed signal has the
// same length as its input and no phase shift.

#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace emotionize {

// Gaussian smoothing with standard deviation `sigma_frames` (in samples); sigma <= 0 copies.
[[nodiscard]] std::vector<glm::vec3> gaussianSmooth(std::span<const glm::vec3> signal,
                                                    double sigma_frames);

// Velocity (units per second) by central differences, one-sided at the ends; a signal of one
// sample has zero velocity.
[[nodiscard]] std::vector<glm::vec3> velocities(std::span<const glm::vec3> signal, double fps);

// |v| of every velocity.
[[nodiscard]] std::vector<float> magnitudes(std::span<const glm::vec3> vectors);

} // namespace emotionize
