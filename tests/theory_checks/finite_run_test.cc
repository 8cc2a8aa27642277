// finite_run (theory_checks/finite_run.h): the run the exact checks share is the run `apibrm run`
// makes (same data), π₀ is all action 0, ν is the data's distribution, continuous domains are refused.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "theory_checks/finite_run.h"

namespace apibrm::theory {
namespace {

TEST(FiniteRun, TheRunOfTheConfig) {
  const FiniteRun run = chain_run(Config::defaults(), 3, "batch");
  EXPECT_EQ(run.data.size(), 1000u);  // 50 episodes of 20 random actions
  ASSERT_EQ(run.q.size(), 3u);
  ASSERT_EQ(run.pi.size(), 3u);
  EXPECT_TRUE(run.pi[0].col(0).isApprox(Vector::Ones(8)));  // π₀ = greedy(Q̂₀ ≡ 0): L everywhere
  EXPECT_NEAR(run.nu.sum(), 1.0, 1e-12);
  EXPECT_GE(run.nu.minCoeff(), 0.0);
  // π_{k+1} is greedy in Q̂_{k+1}
  EXPECT_TRUE(run.pi[1].isApprox(TabularMdp::to_stochastic(TabularMdp::greedy(run.q[0]), 2)));
}

TEST(FiniteRun, RefusesContinuousDomains) {
  Config c = Config::defaults();
  c.set("domain.name=car_on_hill");
  try {
    finite_run(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("domain.name"), std::string::npos);
  }
}

}  // namespace
}  // namespace apibrm::theory
