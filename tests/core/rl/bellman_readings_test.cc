// The two readings of the residual that change verdicts (core/rl/bellman_samples.h): the bias
// coefficient (absorbing 1 − γ(1 − d_t), or the thesis' 1 − γ) and the terminal treatment
// (absorbing, or bootstrap: the next-state term kept). Pinned on the offline pendulum table of
// docs/DEVIATIONS.md K1: seed 1, 300 random episodes (2642 transitions), σ = 0.5, C = 10, ε = 0.01,
// one policy evaluation, the margin and error counts `apibrm run` prints for each bias form.
#include <gtest/gtest.h>

#include "core/domains/registry.h"
#include "core/error.h"
#include "core/rl/api_brm.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"

namespace apibrm {
namespace {

TEST(BellmanReadings, CoefficientsOfATerminalTransition) {
  const auto domain = make_domain("inverted_pendulum");
  const StateActionMap map(*domain);
  const UniformPolicy next(3);
  Transition fall{State::Constant(2, 1.5), 2, -1.0, State::Constant(2, 1.7), true};
  Transition step{State::Constant(2, 0.1), 1, 0.0, State::Constant(2, 0.12), false};
  const Dataset d = {fall, step};
  const double gamma = 0.95;
  const BellmanSamples absorbing =
      build_bellman_samples(d, map, next, gamma, Formulation::per_transition, {BiasCoefficient::absorbing, TerminalReading::absorbing});
  EXPECT_NEAR(absorbing.bias_coef(0), 1.0, 1e-15);  // no next-state term after the fall
  EXPECT_NEAR(absorbing.bias_coef(1), 1 - gamma, 1e-15);
  const BellmanSamples thesis = build_bellman_samples(d, map, next, gamma, Formulation::per_transition);  // the default
  EXPECT_NEAR(thesis.bias_coef(0), 1 - gamma, 1e-15);  // (1 − γ)b on every residual
  EXPECT_EQ(thesis.expansion.offsets, absorbing.expansion.offsets);  // the features are unchanged
  const BellmanSamples bootstrap =
      build_bellman_samples(d, map, next, gamma, Formulation::per_transition, {BiasCoefficient::absorbing, TerminalReading::bootstrap});
  EXPECT_EQ(bootstrap.expansion.offsets[1] - bootstrap.expansion.offsets[0], 4);  // Φ(z) and three −γ/3 Φ(s′, a′)
  EXPECT_NEAR(bootstrap.bias_coef(0), 1 - gamma, 1e-15);
}

TEST(BellmanReadings, Parsing) {
  EXPECT_EQ(parse_bias_coefficient("thesis"), BiasCoefficient::thesis);
  EXPECT_EQ(parse_terminal_reading("bootstrap"), TerminalReading::bootstrap);
  EXPECT_EQ(to_string(BiasCoefficient::absorbing), "absorbing");
  try {
    parse_bias_coefficient("halfway");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("svr.bias_coefficient"), std::string::npos);
  }
  EXPECT_THROW(parse_terminal_reading("never"), ConfigError);
}

// (|S|, |E|) of the one policy evaluation, as `apibrm run --set domain.name=inverted_pendulum
// --set sampling.episodes=300 --set sampling.steps=3000 --set kernel.sigma=0.5 --set svr.C=10
// --set svr.epsilon=0.01 --set api.iterations=1 --set svr.bias_coefficient=absorbing|thesis
// [--set svr.bias=false] [--set svr.tolerance=1e-9]` prints.
std::pair<Index, Index> pendulum_counts(BiasCoefficient bias, bool use_bias, double tolerance = 1e-3) {
  const auto domain = make_domain("inverted_pendulum");
  const StateActionMap map(*domain);
  Rng rng(1);
  const Dataset data = collect_episodes(*domain, UniformPolicy(3), 300, 3000, rng);
  EXPECT_EQ(data.size(), 2642u);
  ApiBrmOptions o;
  o.iterations = 1;
  o.evaluation.C = 10;
  o.evaluation.problem.epsilon = 0.01;
  o.evaluation.problem.use_bias = use_bias;
  o.evaluation.formulation = Formulation::per_transition;
  o.evaluation.readings.bias = bias;
  o.smo.tolerance = tolerance;
  const ApiBrmResult r = offline_api_brm(data, map, StateActionRbf::isotropic(map.dim(), 0.5), domain->discount(), o);
  return {r.iterations.front().svr.n_margin, r.iterations.front().svr.n_error};
}

TEST(BellmanReadings, OfflinePendulumTable) {
  // The absorbing form with a bias is solved to 1e-9, where the counts are the optimum's. At the
  // default 1e-3 its solve runs past the polish (over 10^5 pair steps) and stops at a point that
  // depends on the last bits of exp (glibc picks an FMA exp where the CPU has one): |S| = 54, 58
  // or 59 on the machines tried, |E| = 259-261.
  EXPECT_EQ(pendulum_counts(BiasCoefficient::absorbing, true, 1e-9), (std::pair<Index, Index>{57, 261}));
  EXPECT_EQ(pendulum_counts(BiasCoefficient::absorbing, false), (std::pair<Index, Index>{74, 249}));
  EXPECT_EQ(pendulum_counts(BiasCoefficient::thesis, true), (std::pair<Index, Index>{43, 0}));  // no error vectors
}

}  // namespace
}  // namespace apibrm
