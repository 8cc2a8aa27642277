// make_setup and formulation_of (config/setup.h): the domain, map and kernel of a config, with the
// key named when they do not fit together.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "config/setup.h"
#include "core/error.h"

namespace apibrm {
namespace {

TEST(Setup, DefaultsAreTheThesisChainWalk) {
  const apibrm::Setup s = make_setup(Config::defaults());
  EXPECT_EQ(s.domain->name(), "chain_walk");
  EXPECT_EQ(s.map->dim(), 9);  // 8 one-hot components + the action index (DEVIATIONS CW5)
  EXPECT_TRUE(s.kernel->rbf()->weights().isApprox(Vector::Ones(9)));
  EXPECT_EQ(s.seed, 1);
}

TEST(Setup, WeightsMustMatchTheInput) {
  Config c = Config::defaults();
  c.set("domain.name=inverted_pendulum");
  c.set("kernel.weights=[1, 2, 3]");
  EXPECT_TRUE(make_setup(c).kernel->rbf()->weights().isApprox((Vector(3) << 1, 2, 3).finished()));
  c.set("kernel.weights=[1, 2]");
  try {
    make_setup(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("kernel.weights"), std::string::npos);
  }
  c.set("kernel.weights=[]");
  c.set("experiment.seed=-3");
  EXPECT_THROW(make_setup(c), ConfigError);
}

TEST(Setup, SigmaReadings) {
  Config c = Config::defaults();
  c.set("kernel.sigma=0.5");
  EXPECT_TRUE(make_setup(c).kernel->rbf()->weights().isApprox(Vector::Constant(9, 0.5)));  // weight: w_i = σ (line 7914)
  c.set("kernel.sigma_reading=bandwidth");
  EXPECT_TRUE(make_setup(c).kernel->rbf()->weights().isApprox(Vector::Constant(9, 2.0)));  // bandwidth: w_i = 1/σ
  c.set("kernel.sigma_reading=radius");
  try {
    make_setup(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("kernel.sigma_reading"), std::string::npos);
  }
}

TEST(Setup, PeriodicKernelOnTheCircle) {
  Config c = Config::defaults();
  c.set("domain.name=circle");
  c.set("kernel.type=periodic");
  c.set("kernel.b=4");
  const apibrm::Setup s = make_setup(c);
  ASSERT_NE(s.kernel->periodic(), nullptr);
  EXPECT_EQ(s.kernel->rbf(), nullptr);
  EXPECT_EQ(s.kernel->dim(), 2);  // x and the action index
  EXPECT_TRUE(s.kernel->periodic()->periodic().closed_form());
  const Vector z1 = (*s.map)(State::Constant(1, 0.1), 0), z2 = (*s.map)(State::Constant(1, 0.35), 0);
  EXPECT_NEAR((*s.kernel)(z1, z2), PeriodicKernel(4, 1)(0.25), 1e-15);
  EXPECT_EQ((*s.kernel)(z1, (*s.map)(State::Constant(1, 0.1), 1)), 0.0);
  for (const auto& [kv, key] : {std::pair{"kernel.b=1", "kernel.b"}, {"kernel.terms=0", "kernel.terms"}, {"kernel.type=laplace", "kernel.type"}}) {
    Config bad = c;
    bad.set(kv);
    try {
      make_setup(bad);
      ADD_FAILURE() << kv;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// sampling.next_state = "expectation": the map and the kernel gain the law component (variance
// noise²); every combination it cannot serve is refused naming the key, and "sampled" (the
// default) leaves the hash of the runs recorded before the key alone.
TEST(Setup, ExactExpectationNeedsTheCirclesPeriodicKernel) {
  Config c = Config::defaults();
  for (const std::string kv : {"domain.name=circle", "kernel.type=periodic", "api.iterations=1", "sampling.next_state=expectation"}) c.set(kv);
  const apibrm::Setup s = make_setup(c);
  EXPECT_EQ(s.map->dim(), 3);
  ASSERT_NE(s.kernel->periodic(), nullptr);
  EXPECT_DOUBLE_EQ(s.kernel->periodic()->law_variance(), 0.05 * 0.05);
  for (const std::string kv : {"kernel.type=rbf", "domain.name=chain_walk", "sampling.next_state_draws=2", "api.iterations=2",
                               "sampling.next_state=mean"}) {
    Config bad = c;
    if (kv == "domain.name=chain_walk") bad.set("kernel.type=rbf");
    bad.set(kv);
    try {
      make_setup(bad);
      ADD_FAILURE() << kv;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("sampling.next_state"), std::string::npos) << kv << ": " << e.what();
    }
  }
  Config d = Config::defaults();
  const std::string h = d.hash();
  d.set("sampling.next_state=sampled");
  EXPECT_EQ(d.hash(), h);
}

TEST(Setup, KernelTypeLeavesTheRbfRunsHashAlone) {
  Config c = Config::defaults();
  const std::string h = c.hash();
  c.set("kernel.b=3");  // read only by the periodic kernel
  EXPECT_EQ(c.hash(), h);
  c.set("kernel.type=periodic");
  EXPECT_NE(c.hash(), h);
}

TEST(Setup, FormulationAuto) {
  Config c = Config::defaults();
  EXPECT_EQ(formulation_of(c, true), Formulation::merged_sa);
  EXPECT_EQ(formulation_of(c, false), Formulation::per_transition);
  c.set("api.formulation=per_transition");
  EXPECT_EQ(formulation_of(c, true), Formulation::per_transition);
  c.set("api.formulation=auto");
  c.set("sampling.next_state_draws=4");  // the draws of one (s, a) are averaged by the merge
  EXPECT_EQ(formulation_of(c, false), Formulation::merged_sa);
  c.set("sampling.next_state_draws=0");
  EXPECT_THROW(formulation_of(c, false), ConfigError);
  c.set("sampling.next_state_draws=1");
  c.set("api.formulation=sideways");
  EXPECT_THROW(formulation_of(c, true), ConfigError);
}

}  // namespace
}  // namespace apibrm
