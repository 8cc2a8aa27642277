// Chain walk (thesis §5.5): one-step behaviour computed by hand, the generative model agrees with
// the exact TabularMdp, the shared domain checks (finite rollouts, same seed same trajectory), and
// the registry's error messages.
#include <gtest/gtest.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/domains/registry.h"
#include "core/error.h"

namespace apibrm {
namespace {

State st(double s) { return State::Constant(1, s); }

TEST(ChainWalk, ThesisRewardsAndFeatures) {
  const ChainWalk cw;
  EXPECT_EQ(cw.reward(1), 0.0);
  for (int s = 2; s <= 7; ++s) EXPECT_EQ(cw.reward(s), 1.0);
  EXPECT_EQ(cw.reward(8), 0.0);
  const Vector phi = cw.features(st(3));
  EXPECT_EQ(phi.size(), 8);
  EXPECT_EQ(phi.sum(), 1.0);
  EXPECT_EQ(phi(2), 1.0);
  EXPECT_DOUBLE_EQ(cw.discount(), 0.9);
}

TEST(ChainWalk, OneStepByHand) {
  const ChainWalk::Options o = ChainWalk::Options::variant_defaults("thesis8");
  const ChainWalk cw(o);
  const TabularMdp mdp = *cw.tabular();
  // From state 1 (index 0), action L: intended move clamped, stays w.p. 0.9, moves to 2 w.p. 0.1.
  EXPECT_NEAR(mdp.transition(0)(0, 0), 0.9, 1e-15);
  EXPECT_NEAR(mdp.transition(0)(0, 1), 0.1, 1e-15);
  // From state 4, action R: 5 w.p. 0.9, 3 w.p. 0.1.
  EXPECT_NEAR(mdp.transition(1)(3, 4), 0.9, 1e-15);
  EXPECT_NEAR(mdp.transition(1)(3, 2), 0.1, 1e-15);
  // From state 8, action R: stays w.p. 0.9.
  EXPECT_NEAR(mdp.transition(1)(7, 7), 0.9, 1e-15);
}

TEST(ChainWalk, GenerativeModelMatchesTabularModel) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  Rng rng(42);
  const int draws = 200000;
  for (int s : {1, 4, 8}) {
    for (int a : {0, 1}) {
      Vector freq = Vector::Zero(8);
      for (int k = 0; k < draws; ++k) {
        const StepResult r = cw.step(st(s), a, rng);
        EXPECT_EQ(r.reward, cw.reward(s));
        freq(static_cast<Index>(r.next_state(0)) - 1) += 1.0 / draws;
      }
      // 5 standard deviations of a Bernoulli(0.1) frequency.
      EXPECT_LT((freq - mdp.transition(a).row(s - 1).transpose()).cwiseAbs().maxCoeff(), 5 * std::sqrt(0.09 / draws));
    }
  }
}

TEST(ChainWalk, SharedDomainChecks) {
  for (const char* variant : {"thesis8", "lspi4", "lspi20", "lspi50"}) {
    const auto d = make_domain("chain_walk", {{"variant", std::string(variant)}});
    Rng a(7), b(7);
    State sa = d->initial_state(a), sb = d->initial_state(b);
    for (int k = 0; k < 500; ++k) {
      ASSERT_EQ(sa, sb);
      const StepResult ra = d->step(sa, k % 2, a), rb = d->step(sb, k % 2, b);
      ASSERT_TRUE(ra.next_state.allFinite());
      ASSERT_FALSE(ra.terminal);
      sa = ra.next_state;
      sb = rb.next_state;
    }
  }
}

TEST(ChainWalk, NoiseZeroIsDeterministic) {
  const auto d = make_domain("chain_walk", {{"noise", 0.0}});
  Rng rng(1);
  EXPECT_EQ(d->step(st(4), 1, rng).next_state(0), 5.0);
  EXPECT_EQ(d->step(st(4), 0, rng).next_state(0), 3.0);
}

TEST(ChainWalk, RegistryRejectsBadParameters) {
  EXPECT_THROW(make_domain("no_such_domain"), ConfigError);
  EXPECT_THROW(make_domain("chain_walk", {{"colour", 1.0}}), ConfigError);
  EXPECT_THROW(make_domain("chain_walk", {{"gamma", 1.0}}), ConfigError);
  EXPECT_THROW(make_domain("chain_walk", {{"noise", 1.5}}), ConfigError);
  EXPECT_THROW(make_domain("chain_walk", {{"states", 2.5}}), ConfigError);
  EXPECT_THROW(make_domain("chain_walk", {{"variant", 3.0}}), ConfigError);
  EXPECT_THROW(make_domain("chain_walk", {{"variant", std::string("lspi7")}}), ConfigError);
  try {
    make_domain("chain_walk", {{"gamma", 1.0}});
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("domain.gamma"), std::string::npos) << e.what();
  }
  const auto custom = make_domain("chain_walk", {{"states", 12.0}});
  EXPECT_EQ(custom->tabular()->num_states(), 12);
}

}  // namespace
}  // namespace apibrm
