#include "analysis/joint_fit.hpp"

#include <algorithm>
#include <cmath>

#include "modify/chain.hpp"

namespace emotionize {
namespace {

using Coordinates = std::vector<double>;

double huber(double distance, double delta) {
  return distance <= delta ? 0.5 * distance * distance : delta * (distance - 0.5 * delta);
}

EmotionProfile withCoordinates(const EmotionProfile& start,
                               const std::vector<FitParameter>& parameters, const Coordinates& x) {
  EmotionProfile profile = start;
  for (size_t p = 0; p < parameters.size(); ++p) {
    parameters[p].set(profile, fromCoordinate(parameters[p], x[p]));
  }
  return profile;
}

// Residuals of every pair (generated - real, scaled) at `x`.
struct Evaluation {
  std::vector<FeatureVector> residuals;
  double loss = 0.0;
};

class Problem {
public:
  Problem(const std::vector<FitPair>& pairs, const EmotionProfile& start,
          const std::vector<FitParameter>& parameters, const JointFitOptions& options)
      : pairs_(pairs), start_(start), parameters_(parameters), options_(options) {}

  Result<Evaluation> evaluate(const Coordinates& x) {
    Evaluation e;
    const EmotionProfile profile = withCoordinates(start_, parameters_, x);
    for (const FitPair& pair : pairs_) {
      Result<FeatureVector> generated = generatedChange(pair, profile);
      if (!generated) {
        return generated.error();
      }
      ++evaluations;
      FeatureVector r{};
      for (size_t f = 0; f < r.size(); ++f) {
        r[f] = (*generated)[f] - pair.real_scaled[f];
      }
      e.loss += huber(std::sqrt(squaredLength(r)), options_.huber_delta);
      e.residuals.push_back(r);
    }
    return e;
  }

  // Clamps every coordinate to its parameter's bounds.
  [[nodiscard]] Coordinates bounded(Coordinates x) const {
    for (size_t p = 0; p < x.size(); ++p) {
      x[p] = toCoordinate(parameters_[p], fromCoordinate(parameters_[p], x[p]));
    }
    return x;
  }

  int evaluations = 0;

private:
  const std::vector<FitPair>& pairs_;
  const EmotionProfile& start_;
  const std::vector<FitParameter>& parameters_;
  const JointFitOptions& options_;
};

// Solves the symmetric positive definite system a x = b (Cholesky); a is n x n, row-major.
std::vector<double> solveSpd(std::vector<double> a, std::vector<double> b) {
  const size_t n = b.size();
  for (size_t j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (size_t k = 0; k < j; ++k) {
      d -= a[j * n + k] * a[j * n + k];
    }
    d = std::sqrt(std::max(d, 1e-12));
    a[j * n + j] = d;
    for (size_t i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (size_t k = 0; k < j; ++k) {
        s -= a[i * n + k] * a[j * n + k];
      }
      a[i * n + j] = s / d;
    }
  }
  for (size_t i = 0; i < n; ++i) { // L y = b
    for (size_t k = 0; k < i; ++k) {
      b[i] -= a[i * n + k] * b[k];
    }
    b[i] /= a[i * n + i];
  }
  for (size_t i = n; i-- > 0;) { // L^T x = y
    for (size_t k = i + 1; k < n; ++k) {
      b[i] -= a[k * n + i] * b[k];
    }
    b[i] /= a[i * n + i];
  }
  return b;
}

} // namespace

Result<FeatureVector> generatedChange(const FitPair& pair, const EmotionProfile& profile) {
  Result<EmotionResult> output = applyEmotion(pair.neutral->prepared, profile, ChainOptions{});
  if (!output) {
    return output.error();
  }
  return scaleChange(perceptualChange(
      pair.neutral_features, describeMotion(output->clip, pair.neutral->prepared.mapping())));
}

Result<JointFitResult> fitJointly(const std::vector<FitPair>& pairs, const EmotionProfile& start,
                                  const std::vector<FitParameter>& parameters,
                                  const JointFitOptions& options) {
  if (pairs.empty()) {
    return Error{"", "a joint fit needs at least one pair"};
  }
  Problem problem(pairs, start, parameters, options);
  const size_t n = parameters.size();
  Coordinates x(n);
  for (size_t p = 0; p < n; ++p) {
    x[p] = toCoordinate(parameters[p], parameterValue(parameters[p], start));
  }
  Result<Evaluation> current = problem.evaluate(x);
  if (!current) {
    return current.error();
  }
  JointFitResult result;
  result.start_loss = current->loss;
  double damping = 1e-2;
  bool converged = false;
  while (!converged && result.iterations < options.max_iterations) {
    ++result.iterations;
    // Jacobian per pair by forward differences (backwards at an upper bound).
    std::vector<std::vector<FeatureVector>> columns(n); // columns[p][pair]
    std::vector<double> steps(n);
    for (size_t p = 0; p < n; ++p) {
      Coordinates moved = x;
      moved[p] += options.difference_step;
      moved = problem.bounded(moved);
      if (moved[p] == x[p]) {
        moved[p] -= options.difference_step;
        moved = problem.bounded(moved);
      }
      steps[p] = moved[p] - x[p];
      Result<Evaluation> e = problem.evaluate(moved);
      if (!e) {
        return e.error();
      }
      columns[p] = std::move(e->residuals);
    }
    // Normal equations with each pair weighted by its Huber weight.
    std::vector<double> jtj(n * n, 0.0);
    std::vector<double> jtr(n, 0.0);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const FeatureVector& r = current->residuals[i];
      const double d = std::sqrt(squaredLength(r));
      const double weight = d <= options.huber_delta ? 1.0 : options.huber_delta / d;
      std::vector<FeatureVector> jacobian(n);
      for (size_t p = 0; p < n; ++p) {
        for (size_t f = 0; f < r.size(); ++f) {
          jacobian[p][f] = steps[p] != 0.0 ? (columns[p][i][f] - r[f]) / steps[p] : 0.0;
        }
      }
      for (size_t a = 0; a < n; ++a) {
        jtr[a] += weight * dot(jacobian[a], r);
        for (size_t b = 0; b < n; ++b) {
          jtj[a * n + b] += weight * dot(jacobian[a], jacobian[b]);
        }
      }
    }
    bool improved = false;
    for (int attempt = 0; attempt < 3 && !improved; ++attempt) {
      std::vector<double> system = jtj;
      for (size_t a = 0; a < n; ++a) {
        system[a * n + a] += damping * (jtj[a * n + a] + 1e-3);
      }
      std::vector<double> negative(n);
      for (size_t a = 0; a < n; ++a) {
        negative[a] = -jtr[a];
      }
      const std::vector<double> delta = solveSpd(system, negative);
      Coordinates trial = x;
      for (size_t a = 0; a < n; ++a) {
        trial[a] += delta[a];
      }
      trial = problem.bounded(trial);
      Result<Evaluation> e = problem.evaluate(trial);
      if (!e) {
        return e.error();
      }
      if (e->loss < current->loss) {
        improved = true;
        const double gain = (current->loss - e->loss) / std::max(current->loss, 1e-12);
        x = trial;
        current = std::move(e);
        damping = std::max(damping / 3.0, 1e-4);
        converged = gain < options.min_improvement;
      } else {
        damping *= 4.0;
      }
    }
    converged = converged || !improved;
  }
  result.profile = withCoordinates(start, parameters, x);
  result.loss = current->loss;
  for (const FeatureVector& r : current->residuals) {
    result.pair_distance.push_back(std::sqrt(squaredLength(r)));
  }
  result.evaluations = problem.evaluations;
  return result;
}

} // namespace emotionize
