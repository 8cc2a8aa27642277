// Coverage cases of `check capacity`'s interval (capacity.h): the Fourier kernel on the circle
//   k(x, y) = 1 + Σ_{j=1}^{J} 2 j^{−b} cos(2π j (x − y)),  x ~ U[0, 1),  J = 300,
// whose Mercer eigenvalues are 1 and j^{−b} (each twice), so the entropy exponent is α = 1/b.
// The Gram matrix is built from the feature map (cos, sin of 2π j x), K = Φ W Φᵀ. The estimator is
// the check's: a dense n × n eigenproblem and 50 half-sample refits, so n is at most 2000 here.
// And the circle testbed as `check capacity` sees it: the base Gram matrix of the periodic kernel on
// state-action pairs (per action independent, kernel.b = b) over n transitions of the behaviour chain
// collected as the check collects them (episodes of sampling.steps = 20 from a uniform start, uniform
// actions), whose operator under ν = uniform × uniform has the eigenvalues 1/|A| and j^{−b}/|A| (each
// twice) per action: α = 1/b again, on a dependent sample of pairs.
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <random>

#include "config/config.h"
#include "config/setup.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "theory_checks/capacity_grams.h"

#include "theory_checks/capacity.h"
#include "theory_checks/capacity_tables.h"
#include "theory_checks/coverage_cases.h"

namespace apibrm::theory {

namespace {

constexpr int kTerms = 300;

Matrix fourier_gram(const Vector& x, double b) {
  const Index n = x.size();
  Matrix phi(n, 2 * kTerms + 1);
  Vector w(2 * kTerms + 1);
  phi.col(0).setOnes();
  w(0) = 1.0;
  for (int j = 1; j <= kTerms; ++j) {
    phi.col(2 * j - 1) = (2 * std::numbers::pi * j * x.array()).cos().matrix();
    phi.col(2 * j) = (2 * std::numbers::pi * j * x.array()).sin().matrix();
    w(2 * j - 1) = w(2 * j) = 2 * std::pow(j, -b);
  }
  return phi * w.asDiagonal() * phi.transpose();
}

// A case of α = 1/b whose replication draws a Gram matrix of size n with `gram` and fits it as the check does.
CoverageCase alpha_case(const std::string& name, const std::string& meaning, double b, std::function<Matrix(long, Rng&)> gram) {
  CoverageCase c;
  c.estimator = "capacity";
  c.name = name;
  c.size_meaning = meaning;
  c.min_n = 200;
  c.max_n = 2000;
  c.parameters = {capacity_alpha_doc().name};
  c.truth = {1.0 / b};
  c.replicate = [gram](long n, double level, Rng& rng) {
    const Matrix K = gram(n, rng);
    const CapacityEstimate e = estimate_capacity(K.rows(), [&K](const std::vector<Index>& idx) { return Matrix(K(idx, idx)); }, 50, rng(), level);
    return std::vector<IntervalDraw>{{e.fit.alpha, e.alpha_low, e.alpha_high}};
  };
  return c;
}

CoverageCase fourier_case(double b) {
  return alpha_case("Fourier kernel b = " + std::to_string(static_cast<int>(b)), "points of the sample (a dense n x n eigenproblem)", b,
                    [b](long n, Rng& rng) {
                      std::uniform_real_distribution<double> u(0.0, 1.0);
                      Vector x(n);
                      for (Index i = 0; i < n; ++i) x(i) = u(rng);
                      return fourier_gram(x, b);
                    });
}

CoverageCase circle_case(double b) {
  Config config = Config::defaults();
  for (const std::string& kv : {std::string("domain.name=\"circle\""), std::string("kernel.type=\"periodic\""), "kernel.b=" + std::to_string(b)})
    config.set(kv);
  const auto setup = std::make_shared<const Setup>(make_setup(config));
  const int steps = static_cast<int>(config.integer("sampling.steps"));
  return alpha_case("circle (x; a) periodic b = " + std::to_string(static_cast<int>(b)),
                    "transitions of the behaviour chain (a dense n x n eigenproblem)", b, [setup, steps](long n, Rng& rng) {
                      const Dataset data = collect_transitions(*setup->domain, UniformPolicy(setup->domain->num_actions()), n, steps, rng);
                      return capacity_grams(*setup, data).base;
                    });
}

}  // namespace

std::vector<CoverageCase> capacity_coverage_cases() { return {fourier_case(2.0), fourier_case(3.0), circle_case(2.0), circle_case(3.0)}; }

}  // namespace apibrm::theory
