// Coverage cases of `check mixing`: the processes of mixing_calibration.h, β(1..4) against the exact
// values, with the estimator's defaults (MixingOptions: the chain interval) except max_lag = 4. The
// three finite chains get the plug-in estimator; the two Gaussian AR(1) get the real-valued
// estimators twice: the bin sweep extrapolated to zero width (the default) and the histogram
// (`--real-estimator histogram`), both at the bins rule k = ⌊n^{1/4}⌋. And the circle testbed's
// behaviour chain Z_t = (x_t, a_t) (core/domains/circle; the defaults: three drifts ±0.1, 0, noise
// 0.05), one stationary path (x_0 uniform, uniform actions), the columns x and a, against its exact
// β(1..4) from the Fourier multipliers (circle_truth.h): a real-valued and a discrete column; and its
// position x alone, a nonlinear real-valued Markov chain (a wrapped random walk with a three-point
// drift), against its exact β_x(1..4); both estimators on each. And the chain walk's own data as
// `apibrm run` collects them (core/rl/sampling.h: episodes of sampling.steps = 20 uniform-behaviour
// steps, each from the uniform initial state, which is the behaviour chain's stationary law): the
// states of transitions.csv with its episode column, against the behaviour chain's exact β(1..4).
// And the rate: on the 2-state chain, whose β(a) = 2π₀π₁|λ|^a exactly, the rate b = −log|λ| against
// `--test-rate`'s upper bound (β₀ = 2π₀π₁, κ = 1 given; the bound covers b exactly when the test at
// the true rate does not reject, so its coverage is 1 − the test's size) and against the descriptive
// fit's interval of β̄₁; on the two AR(1), −log φ (the asymptotic rate) against both, β₀ the least
// with β(a) ≤ β₀ φ^a at every lag. And the test's power: 1.5 b against the same bound (a false null).
#include <cmath>
#include <functional>
#include <memory>
#include <random>

#include "core/domains/circle/circle.h"
#include "core/domains/registry.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "theory_checks/circle_truth.h"

#include "theory_checks/coverage_cases.h"
#include "theory_checks/mixing.h"
#include "theory_checks/mixing_calibration.h"

namespace apibrm::theory {

namespace {

constexpr int kLags = 4;

struct SimulatedPath {
  Matrix path;
  std::vector<long> episodes;  // empty: one path
};

// A case of `check mixing`'s defaults (max_lag = 4) on the paths `simulate` draws, with β(1..4) = exact.
CoverageCase path_case(const std::string& name, const Vector& exact, std::function<SimulatedPath(long, Rng&)> simulate, bool histogram,
                       bool percentile) {
  CoverageCase c;
  c.estimator = "mixing";
  c.name = name + (histogram ? " (histogram)" : "");
  c.size_meaning = "steps of the path";
  c.min_n = 1000;
  for (int a = 1; a <= kLags; ++a) {
    c.parameters.push_back("beta(" + std::to_string(a) + ")");
    c.truth.push_back(exact(a - 1));
  }
  c.replicate = [simulate, histogram, percentile](long n, double level, Rng& rng) {
    const SimulatedPath p = simulate(n, rng);
    MixingOptions o;
    o.max_lag = kLags;
    o.level = level;
    o.seed = rng();
    if (percentile) o.interval = MixingInterval::percentile;
    if (histogram) o.real = RealEstimator::histogram;
    const MixingEstimate e = estimate_mixing(p.path, o, p.episodes);
    std::vector<IntervalDraw> d;
    for (int a = 0; a < kLags; ++a) d.push_back({e.beta(a), e.ci_low(a), e.ci_high(a)});
    return d;
  };
  return c;
}

CoverageCase mixing_case(const CalibrationProcess& p, bool histogram, bool percentile) {
  return path_case(p.name, exact_beta(p, kLags), [p](long n, Rng& rng) { return SimulatedPath{simulate_path(p, n, rng), {}}; }, histogram,
                   percentile);
}

// One stationary path of the circle's behaviour chain: x_0 uniform, uniform actions; columns x, a.
Matrix circle_path(const Circle& circle, long n, Rng& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> action(0, circle.num_actions() - 1);
  Matrix path(n, 2);
  State x = State::Constant(1, u(rng));
  for (long t = 0; t < n; ++t) {
    const Action a = action(rng);
    path(t, 0) = x(0);
    path(t, 1) = a;
    x = circle.transition(x, a, rng).next_state;
  }
  return path;
}

// The circle's behaviour chain (x; a), or its position x alone (position = true).
CoverageCase circle_case(bool position, bool histogram, bool percentile) {
  const auto circle = std::make_shared<const Circle>(Circle::Options{});
  const Vector uniform = Vector::Constant(circle->num_actions(), 1.0 / circle->num_actions());
  const CircleTruth truth(*circle, uniform, uniform);
  Vector exact(kLags);
  for (int a = 1; a <= kLags; ++a) exact(a - 1) = position ? truth.position_beta(a) : truth.beta(a);
  return path_case(position ? "circle position x" : "circle behaviour chain (x; a)", exact,
                   [circle, position](long n, Rng& rng) {
                     const Matrix z = circle_path(*circle, n, rng);
                     return SimulatedPath{position ? Matrix(z.col(0)) : z, {}};
                   },
                   histogram, percentile);
}

// The chain walk's transitions as `apibrm run` collects them: the states and their episodes.
CoverageCase chain_walk_case(bool percentile) {
  const std::shared_ptr<const Domain> domain = make_domain("chain_walk");
  const TabularMdp mdp = *domain->tabular();
  Matrix P = Matrix::Zero(mdp.num_states(), mdp.num_states());
  for (int a = 0; a < mdp.num_actions(); ++a) P += mdp.transition(a) / mdp.num_actions();
  const Vector exact = exact_beta_finite_chain(P, kLags);
  return path_case("chain walk transitions.csv (episodes of 20)", exact,
                   [domain](long n, Rng& rng) {
                     const Dataset data = collect_transitions(*domain, UniformPolicy(domain->num_actions()), n, 20, rng);
                     SimulatedPath p{Matrix(n, 1), {}};
                     for (long t = 0; t < n; ++t) {
                       p.path(t, 0) = data[static_cast<size_t>(t)].state(0);
                       p.episodes.push_back(data[static_cast<size_t>(t)].episode);
                     }
                     return p;
                   },
                   false, percentile);
}

// The exponential rate of process p: the fit's interval of β̄₁ (and on a 2-state chain --test-rate's
// upper bound) against −log|λ| (chain) or −log φ (AR(1)).
CoverageCase rate_case(const CalibrationProcess& p, bool percentile) {
  CoverageCase c;
  c.estimator = "mixing";
  c.name = p.name + ": exponential rate";
  c.size_meaning = "steps of the path";
  c.min_n = 1000;
  const bool chain = p.P.size() > 0;
  const double rate = chain ? -std::log(std::abs(p.P(0, 0) + p.P(1, 1) - 1.0)) : -std::log(p.phi);
  // β₀: the chain's exact 2π₀π₁; for AR(1) the least β₀ with β(a) ≤ β₀ φ^a at a = 1..4 (H₀ on its
  // boundary at one lag, where the test is the most liberal it can be on this null).
  double beta0 = 0.0;
  if (chain) beta0 = 2.0 * stationary_distribution(p.P)(0) * stationary_distribution(p.P)(1);
  for (int a = 1; !chain && a <= kLags; ++a) beta0 = std::max(beta0, exact_beta_gaussian_ar1(p.phi, a) * std::exp(rate * a));
  c.parameters.push_back("b (--test-rate bound)");
  c.truth.push_back(rate);
  c.parameters.push_back("beta1 (the fit)");
  c.truth.push_back(rate);
  // Power: H₀ at 1.5 times the rate is false (the process mixes slower than it states); the bound
  // holds 1.5 b exactly when the test of that null does not reject, so this coverage is 1 − power.
  c.parameters.push_back("1.5 b (coverage = 1 - power)");
  c.truth.push_back(1.5 * rate);
  c.replicate = [p, rate, beta0, percentile](long n, double level, Rng& rng) {
    const Matrix path = simulate_path(p, n, rng);
    MixingOptions o;
    o.max_lag = kLags;
    o.level = level;
    o.seed = rng();
    if (percentile) o.interval = MixingInterval::percentile;
    o.test_rate = MixingRateNull{beta0, rate, 1.0};
    const MixingEstimate e = estimate_mixing(path, o);
    std::vector<IntervalDraw> d;
    d.push_back({e.fit.beta1, 0.0, e.rate_test.rate_upper});
    d.push_back({e.fit.beta1, e.beta1_low, e.beta1_high});
    d.push_back({e.fit.beta1, 0.0, e.rate_test.rate_upper});
    return d;
  };
  return c;
}

}  // namespace

std::vector<CoverageCase> mixing_coverage_cases(bool percentile) {
  std::vector<CoverageCase> cases;
  for (const CalibrationProcess& p : calibration_processes()) cases.push_back(mixing_case(p, false, percentile));
  for (const CalibrationProcess& p : calibration_processes())
    if (p.P.size() == 0) cases.push_back(mixing_case(p, true, percentile));
  for (bool position : {false, true})
    for (bool histogram : {false, true}) cases.push_back(circle_case(position, histogram, percentile));
  cases.push_back(chain_walk_case(percentile));
  for (const CalibrationProcess& p : calibration_processes())
    if (p.P.rows() == 2 || p.P.size() == 0) cases.push_back(rate_case(p, percentile));
  return cases;
}

}  // namespace apibrm::theory
