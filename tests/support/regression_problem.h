// Test helper: the noisy regression the SVR solvers' tests share, y = cos x₁ − x₂ + 0.2·noise on
// x ~ N(0, I₂), as an API-BRMε dual: C = 2 and, per sample, c_t = 1 (a terminal transition, one in
// five) or 1 − γ = 0.1, and C_t = multiplicity·C with multiplicities 1-4.
#pragma once

#include <random>

#include "core/svr/problem.h"
#include "core/types.h"

namespace apibrm::testing {

struct RegressionProblem {
  Matrix x;  // n × 2 inputs
  svr::Problem problem;
};

inline RegressionProblem regression_problem(int n, unsigned seed, bool per_sample, bool bias = true, double epsilon = 0.05) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RegressionProblem r;
  r.x.resize(n, 2);
  Vector y(n);
  for (int i = 0; i < n; ++i) {
    r.x(i, 0) = normal(rng);
    r.x(i, 1) = normal(rng);
    y(i) = std::cos(r.x(i, 0)) - r.x(i, 1) + 0.2 * normal(rng);
  }
  r.problem = svr::Problem::uniform(y, 2.0, epsilon, bias);
  if (per_sample)
    for (int i = 0; i < n; ++i) {
      r.problem.bias_coef(i) = u(rng) < 0.2 ? 1.0 : 0.1;
      r.problem.box(i) = 2.0 * (1 + static_cast<int>(u(rng) * 4));
    }
  return r;
}

}  // namespace apibrm::testing
