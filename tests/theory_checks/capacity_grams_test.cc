// The capacity check's Gram matrices (theory_checks/capacity_grams.h): the base Gram matrix is κ
// on the data's points, and the Bellman one is ⟨Ψ̂_t, Ψ̂_p⟩ with Ψ̂_t = Φ(z_t) − γ(1 − d_t)Φ(s′_t, 0)
// (π₀ = greedy(0) takes action 0), written out term by term.
#include <gtest/gtest.h>

#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "theory_checks/capacity_grams.h"

namespace apibrm::theory {
namespace {

TEST(CapacityGrams, EntriesWrittenOut) {
  Config c = Config::defaults();
  c.set("domain.name=inverted_pendulum");
  const apibrm::Setup setup = make_setup(c);
  Rng rng(4);
  const Dataset data = collect_transitions(*setup.domain, UniformPolicy(3), 40, 20, rng);
  const CapacityGrams g = capacity_grams(setup, data);
  ASSERT_EQ(g.base.rows(), 40);
  ASSERT_EQ(g.bellman.rows(), 40);
  const double gamma = setup.domain->discount();
  const auto& k = *setup.kernel;
  const auto& m = *setup.map;
  for (Index t : {0, 7, 19})
    for (Index p : {0, 3, 39}) {
      const Transition& a = data[static_cast<size_t>(t)];
      const Transition& b = data[static_cast<size_t>(p)];
      EXPECT_NEAR(g.base(t, p), k(m(a.state, a.action), m(b.state, b.action)), 1e-14);
      const double ga = a.terminal ? 0 : gamma, gb = b.terminal ? 0 : gamma;
      const double expected = k(m(a.state, a.action), m(b.state, b.action)) - gb * k(m(a.state, a.action), m(b.next_state, 0)) -
                              ga * k(m(a.next_state, 0), m(b.state, b.action)) + ga * gb * k(m(a.next_state, 0), m(b.next_state, 0));
      EXPECT_NEAR(g.bellman(t, p), expected, 1e-12) << t << "," << p;
    }
}

}  // namespace
}  // namespace apibrm::theory
