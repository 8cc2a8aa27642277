// The domain specs (core/domains/domain_spec.h): every domain is found, its parameter table is the
// one list the registry accepts, the documented defaults are the ones the domain uses, and the
// evaluation defaults have the state's dimension.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/domains/domain_spec.h"
#include "core/domains/registry.h"
#include "core/error.h"
#include "core/rl/evaluation.h"

namespace apibrm {
namespace {

TEST(DomainSpec, EveryDomainIsRegistered) {
  const std::vector<std::string> expected = {"bicycle_balance", "bicycle_ride", "car_on_hill", "cart_pole", "chain_walk",
                                             "circle", "inverted_pendulum"};
  EXPECT_EQ(domain_names(), expected);
  for (const DomainSpec& s : domain_specs()) {
    EXPECT_FALSE(s.citation.empty()) << s.name;
    EXPECT_EQ(make_domain(s.name)->name(), s.name);
  }
}

TEST(DomainSpec, UnknownNamesAndParametersAreRefusedByName) {
  try {
    make_domain("bicycle_mars");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("domain.name"), std::string::npos);
  }
  for (const DomainSpec& s : domain_specs()) {
    try {
      make_domain(s.name, {{"colour", 1.0}});
      FAIL() << s.name;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("domain.colour"), std::string::npos) << e.what();
    }
  }
}

// Giving every numeric default explicitly (to the digits printed) leaves the dynamics unchanged.
TEST(DomainSpec, DocumentedDefaultsAreTheDomainsDefaults) {
  for (const DomainSpec& s : domain_specs()) {
    DomainParams given;
    for (const ParameterSpec& p : s.parameters) {
      if (p.fallback.empty()) continue;
      if (p.fallback[0] == '[') {  // an array: "[2, 3, 4]"
        std::vector<double> list;
        for (const char* c = p.fallback.c_str() + 1; *c && *c != ']';) {
          char* end = nullptr;
          list.push_back(std::strtod(c, &end));
          c = end + (*end == ',' ? 1 : 0);
        }
        given[p.name] = list;
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(p.fallback.c_str(), &end);
      if (end == p.fallback.c_str()) given[p.name] = p.fallback;  // a string (variant, integrator)
      else given[p.name] = v;
    }
    const auto plain = make_domain(s.name), documented = make_domain(s.name, given);
    Rng r1(3), r2(3);
    State a = plain->initial_state(r1), b = documented->initial_state(r2);
    ASSERT_TRUE(a.isApprox(b, 1e-12)) << s.name;
    for (int t = 0; t < 20; ++t) {
      const StepResult x = plain->step(a, t % plain->num_actions(), r1), y = documented->step(b, t % plain->num_actions(), r2);
      EXPECT_NEAR((x.next_state - y.next_state).cwiseAbs().maxCoeff(), 0.0, 1e-3) << s.name << " step " << t;
      EXPECT_NEAR(x.reward, y.reward, 1e-3) << s.name;
      if (x.terminal) break;
      a = x.next_state;
      b = y.next_state;
    }
  }
}

TEST(DomainSpec, ContinuousDomainsHaveEvaluationDefaultsOfTheirDimension) {
  for (const DomainSpec& s : domain_specs()) {
    const auto d = make_domain(s.name);
    if (d->tabular()) {
      EXPECT_FALSE(s.outputs.has_value()) << s.name;
      continue;
    }
    ASSERT_TRUE(s.outputs.has_value()) << s.name;
    const OutputDefaults& o = *s.outputs;
    EXPECT_EQ(o.evaluation.low.size(), static_cast<size_t>(d->state_dim())) << s.name;
    EXPECT_EQ(o.slice.counts.size(), static_cast<size_t>(d->state_dim())) << s.name;
    EXPECT_EQ(o.trajectory_start.size(), static_cast<size_t>(d->state_dim())) << s.name;
    EXPECT_GE(state_grid(o.evaluation.low, o.evaluation.high, o.evaluation.counts).size(), 8u) << s.name;
  }
  const OutputDefaults& car = *domain_spec("car_on_hill").outputs;
  EXPECT_EQ(state_grid(car.evaluation.low, car.evaluation.high, car.evaluation.counts).size(), 289u);  // Ernst et al. 2005
}

TEST(DomainSpec, PendulumActionNamesFollowTheForce) {
  EXPECT_EQ(make_domain("inverted_pendulum")->action_names(), (std::vector<std::string>{"-50N", "0N", "+50N"}));
  EXPECT_EQ(make_domain("inverted_pendulum", {{"force", 20.0}})->action_names(), (std::vector<std::string>{"-20N", "0N", "+20N"}));
}

}  // namespace
}  // namespace apibrm
