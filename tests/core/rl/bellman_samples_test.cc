// Bellman samples (core/rl/bellman_samples.h) built by hand on a two-state toy: per transition,
// Ψ̂_t = Φ(z_t) − γ(1 − d_t)Φ(s′_t, π(s′_t)) with c_t = 1 − γ(1 − d_t); identical transitions merge
// with C_t = multiplicity·C; merged_sa averages a (s, a) group (eq. 3.74) with C_i = n_i·C.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/domains/circle/circle.h"
#include "core/error.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/policy.h"

namespace apibrm {
namespace {

Transition tr(double s, Action a, double r, double s2, bool terminal = false) {
  return {State::Constant(1, s), a, r, State::Constant(1, s2), terminal};
}

struct Toy {
  ChainWalk domain;
  StateActionMap map{domain};
  UniformPolicy next{2};  // π(a′|s′) = ½: both next actions enter with γ/2
  Toy() : domain([] {
            ChainWalk::Options o;
            o.states = 2;
            o.reward_states = {2};
            return o;
          }()) {}
};

TEST(BellmanSamples, PerTransitionCoefficientsAndTerminals) {
  Toy t;
  const double gamma = 0.9;
  const Dataset d = {tr(1, 0, 0.0, 2), tr(2, 1, 1.0, 2, true)};
  const BellmanSamples s =
      build_bellman_samples(d, t.map, t.next, gamma, Formulation::per_transition, {BiasCoefficient::absorbing});
  ASSERT_EQ(s.expansion.size(), 2);
  EXPECT_NEAR(s.bias_coef(0), 1 - gamma, 1e-15);  // 1 − γ·(½ + ½)
  EXPECT_NEAR(s.bias_coef(1), 1.0, 1e-15);        // terminal: no next-state term
  // The default reading is the thesis' (1 − γ) on every sample, the terminal one included.
  const BellmanSamples th = build_bellman_samples(d, t.map, t.next, gamma, Formulation::per_transition);
  EXPECT_NEAR(th.bias_coef(0), 1 - gamma, 1e-15);
  EXPECT_NEAR(th.bias_coef(1), 1 - gamma, 1e-15);
  EXPECT_EQ(s.target(1), 1.0);
  // sample 0: +1 on z(1, 0), −γ/2 on z(2, 0) and z(2, 1)
  const auto& e = s.expansion;
  EXPECT_EQ(e.offsets[1] - e.offsets[0], 3);
  EXPECT_EQ(e.offsets[2] - e.offsets[1], 1);
  EXPECT_TRUE(s.expansion.bias_coefficients().isApprox(s.bias_coef));
}

TEST(BellmanSamples, IdenticalTransitionsMergeWithMultiplicityBounds) {
  Toy t;
  const Dataset d = {tr(1, 0, 0.0, 2), tr(1, 0, 0.0, 2), tr(1, 0, 0.0, 2), tr(2, 1, 1.0, 1)};
  const BellmanSamples s = build_bellman_samples(d, t.map, t.next, 0.9, Formulation::per_transition);
  ASSERT_EQ(s.expansion.size(), 2);
  EXPECT_EQ(s.count, (std::vector<Index>{3, 1}));
  const svr::Problem p = s.problem(2.0, svr::ProblemSettings{0.05, true});
  EXPECT_TRUE(p.box.isApprox((Vector(2) << 6.0, 2.0).finished()));
  EXPECT_EQ(p.settings.epsilon, 0.05);
}

TEST(BellmanSamples, MergedSaAveragesTheGroup) {
  Toy t;
  const double gamma = 0.9;
  // (1, R) three times: twice to 2 with reward 0, once (a slip) to 1 with reward 0.
  const Dataset d = {tr(1, 1, 0.0, 2), tr(1, 1, 0.0, 2), tr(1, 1, 0.0, 1)};
  const BellmanSamples s = build_bellman_samples(d, t.map, t.next, gamma, Formulation::merged_sa);
  ASSERT_EQ(s.expansion.size(), 1);
  EXPECT_EQ(s.count, (std::vector<Index>{3}));
  EXPECT_NEAR(s.bias_coef(0), 1 - gamma, 1e-15);
  // Ψ̄ = Φ(1, R) − γ[(2/3)·½(Φ(2,L) + Φ(2,R)) + (1/3)·½(Φ(1,L) + Φ(1,R))]: Φ(1, R) has 1 − γ/6.
  const auto& e = s.expansion;
  double on_own_point = 0, total_next = 0;
  for (Index k = e.offsets[0]; k < e.offsets[1]; ++k) {
    const Vector z = e.points.row(e.point[static_cast<size_t>(k)]).transpose();
    if (z.isApprox(t.map(State::Constant(1, 1), 1))) on_own_point = e.coef[static_cast<size_t>(k)];
    else total_next += e.coef[static_cast<size_t>(k)];
  }
  EXPECT_NEAR(on_own_point, 1 - gamma / 6, 1e-15);
  EXPECT_NEAR(total_next, -gamma * 5.0 / 6, 1e-15);
}

// sampling.next_state = "expectation": the next-state term of each transition is the law point of
// (x + d_a, a′) with coefficient −γ π(a′), whatever s′ was sampled, so transitions that differ
// only in s′ merge; a state-dependent next-state policy or a map without law points is refused.
TEST(BellmanSamples, ExpectationUsesTheLawPointAndIgnoresTheSampledNextState) {
  const Circle circle(Circle::Options{});
  const StateActionMap map(circle, ActionEncoding::index, true);
  const GreedyPolicy pi0(std::make_shared<ZeroQFunction>(3), 3);  // action 0 everywhere
  BellmanReadings ex;
  ex.next_term = NextStateTerm::expectation;
  const double gamma = 0.9;
  const Dataset d = {tr(0.25, 2, 0.5, 0.41), tr(0.25, 2, 0.5, 0.29), tr(0.95, 0, -0.1, 0.88)};
  const BellmanSamples s = build_bellman_samples(d, map, pi0, gamma, Formulation::per_transition, ex);
  ASSERT_EQ(s.expansion.size(), 2);  // the first two merged
  EXPECT_EQ(s.count[0], 2);
  const auto term = [&](Index t, Index k) { return s.expansion.points.row(s.expansion.point[static_cast<size_t>(s.expansion.offsets[static_cast<size_t>(t)] + k)]); };
  ASSERT_EQ(s.expansion.offsets[1], 2);
  EXPECT_TRUE(term(0, 0) == map(State::Constant(1, 0.25), 2).transpose());
  EXPECT_NEAR(term(0, 1)(0), 0.35, 1e-15);  // x + d_2 = 0.25 + 0.1
  EXPECT_EQ(term(0, 1)(1), map.action_part(0)(0));  // a′ = 0
  EXPECT_EQ(term(0, 1)(2), 1.0);            // a law point
  EXPECT_NEAR(s.expansion.coef[1], -gamma, 1e-15);
  EXPECT_NEAR(term(1, 1)(0), 0.85, 1e-15);  // 0.95 − 0.1
  const auto refused = [&](const StateActionMap& m, const Policy& p) {
    try {
      build_bellman_samples(d, m, p, gamma, Formulation::per_transition, ex);
    } catch (const ConfigError& e) {
      return std::string(e.what()).find("sampling.next_state") != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused(StateActionMap(circle), pi0));
  struct Varies final : QFunction {
    Vector values(const State& s) const override { return Vector::Constant(3, s(0)); }
  };
  EXPECT_TRUE(refused(map, GreedyPolicy(std::make_shared<Varies>(), 3)));
  EXPECT_TRUE(build_bellman_samples(d, map, UniformPolicy(3), gamma, Formulation::merged_sa, ex).expansion.size() == 2);
}

}  // namespace
}  // namespace apibrm
