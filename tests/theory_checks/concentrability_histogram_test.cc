// Histogram concentrability (theory_checks/concentrability_histogram.h) against ground truth:
//   - two Gaussians, μ = N(δ, 1), ν = N(0, 1): c² = ∫ μ²/ν = exp(δ²); the estimate is ≤ the truth up
//     to sampling noise, grows as the partition is refined, and is close at 64 bins;
//   - chain walk, where one cell per state (2 bins on each one-hot coordinate) is exact: the sampled
//     μ_m = ρ(P^π)^m against concentrability_c1(m1 = 0, m2 = m) with ν the sample's frequencies;
//   - terminated trajectories leave μ_m (mass < 1 on the pendulum), and empty input is an error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/domains/registry.h"
#include "core/error.h"
#include "core/rl/sampling.h"
#include "theory_checks/concentrability.h"
#include "theory_checks/concentrability_histogram.h"

namespace apibrm::theory {
namespace {

StateActionSample gaussian_sample(double mean, long n, Rng& rng) {
  std::normal_distribution<double> g(mean, 1.0);
  StateActionSample s;
  s.features.resize(n, 1);
  for (long t = 0; t < n; ++t) {
    s.features(t, 0) = g(rng);
    s.actions.push_back(0);
  }
  return s;
}

TEST(HistogramConcentrability, TwoGaussiansUnderestimateAndConvergeUnderRefinement) {
  Rng rng(3);
  const double delta = 0.5, exact = std::exp(0.5 * delta * delta);
  const StateActionSample mu = gaussian_sample(delta, 200000, rng), nu = gaussian_sample(0.0, 200000, rng);
  double previous = 0;
  for (int bins : {1, 2, 4, 8, 16, 64}) {
    const HistogramConcentrability h = histogram_concentrability(mu, nu, bins);
    EXPECT_LE(h.c, exact + 0.01) << bins;
    EXPECT_GE(h.c, previous - 0.005) << bins;  // refinement does not lower it (beyond noise)
    previous = h.c;
  }
  EXPECT_NEAR(histogram_concentrability(mu, nu, 1).c, 1.0, 0.01);
  EXPECT_NEAR(previous, exact, 0.02);
  EXPECT_LT(histogram_concentrability(mu, nu, 64).uncovered_mass, 0.01);
}

TEST(HistogramConcentrability, EqualsTheExactValueOnChainWalk) {
  const auto domain = make_domain("chain_walk", {{"variant", "thesis8"}});
  const TabularMdp mdp = *domain->tabular();
  const Index ns = mdp.num_states();
  const UniformPolicy pi(2);
  Rng rng(9);
  // ν: the uniform behaviour's data; its empirical distribution is the exact ν.
  const Dataset data = collect_transitions(*domain, pi, 100000, 20, rng);
  StateActionSample nu;
  nu.features.resize(static_cast<Index>(data.size()), ns);
  Vector nu_exact = Vector::Zero(ns * 2);
  for (size_t t = 0; t < data.size(); ++t) {
    nu.features.row(static_cast<Index>(t)) = domain->features(data[t].state).transpose();
    nu.actions.push_back(data[t].action);
    nu_exact(domain->tabular_index(data[t].state) * 2 + data[t].action) += 1.0 / static_cast<double>(data.size());
  }
  // ρ(s, a) = uniform initial state × π(a|s).
  const Vector rho = Vector::Constant(ns * 2, 1.0 / static_cast<double>(ns * 2));
  const TabularPolicy uniform = Matrix::Constant(ns, 2, 0.5);
  const std::vector<StateActionSample> mus = propagate_distribution(*domain, pi, 3, 100000, rng);
  for (int m = 0; m <= 3; ++m) {
    const double exact = concentrability_c1(mdp, rho, nu_exact, uniform, uniform, 0, m);
    const HistogramConcentrability h = histogram_concentrability(mus[static_cast<size_t>(m)], nu, 2);
    EXPECT_NEAR(h.c, exact, 0.01 * exact) << "m = " << m;
    EXPECT_EQ(h.cells, ns * 2);
    EXPECT_DOUBLE_EQ(h.uncovered_mass, 0.0);
    EXPECT_DOUBLE_EQ(mus[static_cast<size_t>(m)].mass, 1.0);
  }
}

TEST(HistogramConcentrability, TerminatedTrajectoriesLeaveTheDistribution) {
  const auto domain = make_domain("inverted_pendulum", {});
  const UniformPolicy pi(domain->num_actions());
  Rng rng(4);
  const std::vector<StateActionSample> mus = propagate_distribution(*domain, pi, 30, 2000, rng);
  EXPECT_DOUBLE_EQ(mus[0].mass, 1.0);
  EXPECT_LT(mus[30].mass, 0.5);  // a random policy drops the pendulum in about 9 steps
  for (size_t m = 1; m < mus.size(); ++m) EXPECT_LE(mus[m].mass, mus[m - 1].mass);
  StateActionSample empty;
  empty.features.resize(0, 2);
  EXPECT_THROW(histogram_concentrability(mus[0], empty, 4), InputError);
}

}  // namespace
}  // namespace apibrm::theory
