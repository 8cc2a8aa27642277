// core/rl/baselines/lspi.h against known answers and a peer:
//   - dlib's lspi (Debian libdlib-dev) on the same chain-walk samples, basis (1, s, s² per action)
//     and λ: the weights after k iterations agree to 1e-8 for every k (dlib's set_max_iterations);
//   - with a complete basis (narrow Gaussians on the 8 states) and data whose counts are the
//     exact transition probabilities, LSTD-Q is exact policy evaluation, so LSPI ends at Q*;
//   - LSPI finds the optimal policies of the 4-state chain (RRLL) and the thesis' 8-state chain
//     (RRRRLLLL) from random-action data as in thesis lines 8032-8054;
//   - LSBRM's normal equations; a terminal transition has no next-state term; bad input.
#include <gtest/gtest.h>

#include <dlib/control.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/error.h"
#include "core/rl/baselines/lspi.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "core/rl/tabulate.h"

namespace apibrm {
namespace {

LinearBasis quadratic(int num_actions = 2) {
  return LinearBasis(std::make_shared<PolynomialBasis>(std::vector<int>{0}, 2), num_actions);
}

// dlib's feature-extractor concept over our basis (the peer sees only φ(s, a) and its own argmax).
struct DlibFeatures {
  typedef double state_type;
  typedef int action_type;
  const static bool force_last_weight_to_1 = false;
  unsigned long num_features() const { return 6; }
  void get_features(const double& s, const int& a, dlib::matrix<double, 0, 1>& f) const {
    const Vector phi = quadratic().features(State::Constant(1, s), a);
    f.set_size(phi.size());
    for (Index i = 0; i < phi.size(); ++i) f(i) = phi(i);
  }
  int find_best_action(const double& s, const dlib::matrix<double, 0, 1>& w) const {
    int best = 0;
    double best_q = -1e300;
    for (int a = 0; a < 2; ++a) {
      dlib::matrix<double, 0, 1> f;
      get_features(s, a, f);
      const double q = dlib::dot(f, w);
      if (q > best_q) best = a, best_q = q;  // strictly greater: ties to the lowest index, as ours
    }
    return best;
  }
};

Dataset chain_data(const std::string& variant, int episodes, int steps, std::uint64_t seed) {
  const ChainWalk domain(ChainWalk::Options::variant_defaults(variant));
  Rng rng(seed);
  return collect_episodes(domain, UniformPolicy(2), episodes, steps, rng);
}

TEST(Lspi, EqualsDlibAfterEveryIteration) {
  const Dataset data = chain_data("thesis8", 50, 20, 3);
  std::vector<dlib::process_sample<DlibFeatures>> samples;
  for (const Transition& t : data) samples.emplace_back(t.state(0), t.action, t.next_state(0), t.reward);
  int changed = 0;
  for (int k = 1; k <= 8; ++k) {
    dlib::lspi<DlibFeatures> peer;
    peer.set_discount(0.9);
    peer.set_lambda(0.01);
    peer.set_epsilon(1e-300);
    peer.set_max_iterations(static_cast<unsigned long>(k));
    const dlib::matrix<double, 0, 1> theirs = peer.train(samples).get_weights();
    LspiSettings s;
    s.max_iterations = k;
    s.tolerance = 0;
    const LspiResult ours = lspi(data, quadratic(), 0.9, s);
    ASSERT_EQ(ours.q->weights().size(), 6);
    for (Index i = 0; i < 6; ++i) EXPECT_NEAR(ours.q->weights()(i), theirs(i), 1e-8) << "k = " << k << ", weight " << i;
    changed += ours.iterations.back().policy_changes > 0;
  }
  EXPECT_GE(changed, 1);  // the policy did change along the way: the comparison covers more than one policy
}

// Every (s, a) with 9 copies of its intended move and 1 of the opposite one: the empirical model
// is the exact chain walk (noise 0.1), so a complete basis makes LSTD-Q exact.
TEST(Lspi, CompleteBasisAndExactCountsGiveQStar) {
  const ChainWalk domain;  // thesis8
  Dataset data;
  for (int s = 1; s <= 8; ++s)
    for (int a = 0; a < 2; ++a) {
      const int dir = a == 1 ? 1 : -1;
      for (int c = 0; c < 10; ++c) {
        const int next = std::clamp(s + (c < 9 ? dir : -dir), 1, 8);
        data.push_back({State::Constant(1, s), a, domain.reward(s), State::Constant(1, next), false});
      }
    }
  LspiSettings set;
  set.lambda = 0;
  // Narrow Gaussians on the 8 states and a constant: they span every function of the state.
  const LinearBasis basis(std::make_shared<RbfGridBasis>(std::vector<int>{0}, Vector::Constant(1, 1.0), Vector::Constant(1, 8.0),
                                                         std::vector<int>{8}, Vector::Constant(1, 0.5)),
                          2);
  const LspiResult r = lspi(data, basis, 0.9, set);
  EXPECT_EQ(r.stop, "policy unchanged");
  const Matrix q_star = domain.tabular()->policy_iteration().q;
  const Matrix q = tabulate(*r.q, domain, 8);
  EXPECT_LT((q - q_star).cwiseAbs().maxCoeff(), 1e-6) << q << "\n\n" << q_star;
}

std::string learned_policy(const LspiResult& r, const ChainWalk& domain) {
  std::string p;
  for (int s = 1; s <= domain.options().states; ++s) p += r.q->greedy_action(State::Constant(1, s)) == 1 ? "R" : "L";
  return p;
}

TEST(Lspi, FindsTheOptimalChainPolicies) {
  const ChainWalk four(ChainWalk::Options::variant_defaults("lspi4")), eight;
  const LspiResult r4 = lspi(chain_data("lspi4", 200, 20, 1), quadratic(), 0.9, {});
  EXPECT_EQ(learned_policy(r4, four), "RRLL");
  const LspiResult r8 = lspi(chain_data("thesis8", 50, 20, 1), quadratic(), 0.9, {});
  EXPECT_EQ(learned_policy(r8, eight), "RRRRLLLL");
}

// LSBRM's w solves (λI + Σ u uᵀ) w = Σ u r with u = φ − γφ': check the normal equations directly.
TEST(Lspi, LsbrmSolvesItsNormalEquations) {
  const Dataset data = chain_data("thesis8", 20, 20, 5);
  LspiSettings s;
  s.fit = LinearFit::bellman_residual;
  s.max_iterations = 1;
  const LinearBasis basis = quadratic();
  const LspiResult r = lspi(data, basis, 0.9, s);
  Matrix A = 0.01 * Matrix::Identity(6, 6);
  Vector b = Vector::Zero(6);
  for (const Transition& t : data) {
    const Vector u = basis.features(t.state, t.action) - 0.9 * basis.features(t.next_state, 0);  // π_1 = action 0
    A += u * u.transpose();
    b += t.reward * u;
  }
  EXPECT_LT((A * r.q->weights() - b).norm(), 1e-9 * b.norm());
}

TEST(Lspi, TerminalTransitionsHaveNoNextStateTerm) {
  // One transition, terminal, reward 2, λ = 0: Q(s, a) = 2 exactly, whatever s' is.
  const Dataset data = {{State::Constant(1, 1.0), 0, 2.0, State::Constant(1, 5.0), true}};
  LspiSettings s;
  s.lambda = 0;
  const LinearBasis basis(std::make_shared<PolynomialBasis>(std::vector<int>{0}, 1), 1);
  const LspiResult r = lspi(data, basis, 0.9, s);
  EXPECT_NEAR(r.q->values(State::Constant(1, 1.0))(0), 2.0, 1e-12);
}

TEST(Lspi, BadInputIsRefused) {
  EXPECT_THROW(lspi({}, quadratic(), 0.9, {}), InputError);
  const Dataset bad = {{State::Constant(1, 1.0), 2, 0.0, State::Constant(1, 1.0), false}};
  EXPECT_THROW(lspi(bad, quadratic(), 0.9, {}), InputError);
  LspiSettings s;
  s.lambda = -1;
  try {
    lspi(chain_data("thesis8", 2, 5, 1), quadratic(), 0.9, s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lspi.lambda"), std::string::npos);
  }
}

}  // namespace
}  // namespace apibrm
