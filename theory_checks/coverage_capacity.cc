// Coverage cases of `check capacity`'s intervals, on kernels whose Mercer spectrum is known, so the
// population effective dimension N(λ) = Σ μ_i/(μ_i + λ) and its slope α_n over the check's range at
// size n (effective_dimension.h) are exact (truth_at):
//   Fourier kernel b   k(x, y) = 1 + Σ_{j≤300} 2 j^{−b} cos 2πj(x − y), x ~ U[0, 1): μ = 1, j^{−b} twice
//                      (fourier_kernel.h; α_n → 1/b);
//   Gaussian kernel    exp(−(x − y)²/(2ℓ²)), ℓ = 1/2, x ~ N(0, 1): μ_k = √(2a/A) B^k, k ≥ 0, with
//                      a = 1/4, b = 1/(2ℓ²), c = √(a² + 2ab), A = a + b + c, B = b/A (Rasmussen &
//                      Williams 2006, eq. 4.41): a geometric spectrum, α_n → 0 (super-polynomial);
//   circle periodic b  the circle testbed's base Gram matrix over the check's own data (episodes of
//                      sampling.steps = 20 from a uniform start, uniform actions: a dependent sample of
//                      pairs), whose operator under ν = uniform × uniform has the eigenvalues 1/|A| and
//                      j^{−b}/|A| (each twice) per action (b = 2: every j, the closed-form kernel; the
//                      tail past j = 10⁵ added to first order, 2 J^{1−b} / ((b − 1) λ)).
// The window fit's cases (" (window)", the dense eigenproblem, n ≤ 2000) keep their truth 1/b: that
// interval is a spread (DEVIATIONS T13).
#include <cmath>
#include <functional>
#include <memory>
#include <random>

#include "config/config.h"
#include "config/setup.h"
#include "core/kernels/feature_kernel.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "theory_checks/capacity.h"
#include "theory_checks/capacity_grams.h"
#include "theory_checks/capacity_tables.h"
#include "theory_checks/coverage_cases.h"
#include "theory_checks/effective_dimension.h"
#include "theory_checks/fourier_kernel.h"

namespace apibrm::theory {

namespace {

using KernelDraw = std::function<std::unique_ptr<KernelMatrix>(long n, Rng& rng)>;

Vector uniform_points(long n, Rng& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vector x(n);
  for (Index i = 0; i < n; ++i) x(i) = u(rng);
  return x;
}

// The effective dimension's α on a drawn kernel matrix, against the population slope of `mu` (times
// `copies` identical blocks) over the range at n, plus `tail(λ)`.
CoverageCase dimension_case(const std::string& name, const std::string& meaning, Vector mu, double copies,
                            std::function<double(double)> tail, KernelDraw draw, long max_n) {
  CoverageCase c;
  c.estimator = "capacity";
  c.name = name;
  c.size_meaning = meaning;
  c.min_n = 2048;
  c.max_n = max_n;
  c.parameters = {capacity_alpha_doc().name};
  c.truth = {std::nan("")};
  c.truth_at = [mu, copies, tail](long n) {
    const std::vector<double> lambdas = effective_dimension_lambdas(n);
    std::vector<double> dims = effective_dimension(mu, lambdas);
    for (size_t j = 0; j < dims.size(); ++j) dims[j] = copies * (dims[j] + tail(lambdas[j]));
    return std::vector<double>{effective_dimension_slope(lambdas, dims)};
  };
  c.replicate = [draw](long n, double level, Rng& rng) {
    const std::unique_ptr<KernelMatrix> K = draw(n, rng);
    const PivotedCholesky f = pivoted_cholesky(*K, 2000, effective_dimension_tolerance(n));
    const DimensionFit e = fit_effective_dimension(f, level);  // the interval only: no nested fits
    return std::vector<IntervalDraw>{{e.alpha, e.alpha_low, e.alpha_high, e.standard_error, e.conservative ? e.alpha_truncation : 0.0,
                                      e.conservative ? "conservative" : "jackknife"}};
  };
  return c;
}

double no_tail(double) { return 0.0; }

CoverageCase fourier_case(double b) {
  return dimension_case("Fourier kernel b = " + std::to_string(static_cast<int>(b)), "points of the sample", fourier_eigenvalues(b), 1.0, no_tail,
                        [b](long n, Rng& rng) { return std::make_unique<FeatureGram>(fourier_features(uniform_points(n, rng), b)); }, 100000);
}

CoverageCase gaussian_case() {
  const double length = 0.5, a = 0.25, b = 1 / (2 * length * length), c = std::sqrt(a * a + 2 * a * b), A = a + b + c, B = b / A;
  std::vector<double> mu;
  for (double m = std::sqrt(2 * a / A); m > 1e-300; m *= B) mu.push_back(m);
  return dimension_case("Gaussian kernel on normal inputs", "points of the sample", Eigen::Map<Vector>(mu.data(), static_cast<Index>(mu.size())),
                        1.0, no_tail, [b](long n, Rng& rng) {
                          std::normal_distribution<double> g(0.0, 1.0);
                          Matrix x(n, 1);
                          for (Index i = 0; i < n; ++i) x(i, 0) = g(rng);
                          return std::make_unique<FeatureKernelMatrix>(std::move(x), FeatureKernelMatrix::Type::rbf, b);
                        }, 100000);
}

std::shared_ptr<const Setup> circle_setup(double b) {
  Config config = Config::defaults();
  for (const std::string& kv : {std::string("domain.name=\"circle\""), std::string("kernel.type=\"periodic\""), "kernel.b=" + std::to_string(b)})
    config.set(kv);
  return std::make_shared<const Setup>(make_setup(config));
}

CoverageCase circle_case(double b) {
  const auto setup = circle_setup(b);
  const int steps = static_cast<int>(Config::defaults().integer("sampling.steps"));
  const int terms = b == 2.0 ? 100000 : static_cast<int>(Config::defaults().integer("kernel.terms"));
  const double actions = setup->domain->num_actions();
  const auto tail = [b, terms, actions](double lambda) { return b == 2.0 ? 2 * std::pow(terms, 1 - b) / ((b - 1) * actions * lambda) : 0.0; };
  return dimension_case("circle (x; a) periodic b = " + std::to_string(static_cast<int>(b)), "transitions of the behaviour chain",
                        fourier_eigenvalues(b, terms) / actions, actions, tail, [setup, steps](long n, Rng& rng) {
                          const Dataset data = collect_transitions(*setup->domain, UniformPolicy(setup->domain->num_actions()), n, steps, rng);
                          return std::move(capacity_kernels(*setup, data).base);
                        }, 100000);
}

// The window fit (capacity.h) on a dense Gram matrix, truth 1/b.
CoverageCase window_case(const std::string& name, const std::string& meaning, double b, std::function<Matrix(long, Rng&)> gram) {
  CoverageCase c;
  c.estimator = "capacity";
  c.name = name + " (window)";
  c.size_meaning = meaning + " (a dense n x n eigenproblem)";
  c.min_n = 200;
  c.max_n = 2000;
  c.parameters = {capacity_alpha_doc().name};
  c.truth = {1.0 / b};
  c.replicate = [gram](long n, double level, Rng& rng) {
    const Matrix K = gram(n, rng);
    const CapacityEstimate e = estimate_capacity(K.rows(), [&K](const std::vector<Index>& idx) { return Matrix(K(idx, idx)); }, 50, rng(), level);
    return std::vector<IntervalDraw>{{e.fit.alpha, e.alpha_low, e.alpha_high, std::nan(""), 0.0, "spread"}};
  };
  return c;
}

CoverageCase fourier_window_case(double b) {
  return window_case("Fourier kernel b = " + std::to_string(static_cast<int>(b)), "points of the sample", b, [b](long n, Rng& rng) {
    const Matrix phi = fourier_features(uniform_points(n, rng), b);
    return Matrix(phi * phi.transpose());
  });
}

CoverageCase circle_window_case(double b) {
  const auto setup = circle_setup(b);
  const int steps = static_cast<int>(Config::defaults().integer("sampling.steps"));
  return window_case("circle (x; a) periodic b = " + std::to_string(static_cast<int>(b)), "transitions of the behaviour chain", b,
                     [setup, steps](long n, Rng& rng) {
                       const Dataset data = collect_transitions(*setup->domain, UniformPolicy(setup->domain->num_actions()), n, steps, rng);
                       return capacity_grams(*setup, data).base;
                     });
}

}  // namespace

std::vector<CoverageCase> capacity_coverage_cases() {
  return {fourier_case(2.0),        fourier_case(3.0),        gaussian_case(),          circle_case(2.0),         circle_case(3.0),
          fourier_window_case(2.0), fourier_window_case(3.0), circle_window_case(2.0), circle_window_case(3.0)};
}

}  // namespace apibrm::theory
