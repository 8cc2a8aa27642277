// svr::Problem and the solver settings: validation names the field, uniform() fills c_t = 1 and
// C_t = C, and the settings' defaults are the documented ones.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/error.h"
#include "core/svr/problem.h"
#include "core/svr/settings.h"

namespace apibrm::svr {
namespace {

std::string error_of(const Problem& p) {
  try {
    p.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Problem, UniformFillsCoefficientsAndBounds) {
  const Problem p = Problem::uniform(Vector::Constant(4, 2.0), 3.0, 0.2, false);
  EXPECT_EQ(p.size(), 4);
  EXPECT_TRUE(p.bias_coef.isApprox(Vector::Ones(4)));
  EXPECT_TRUE(p.box.isApprox(Vector::Constant(4, 3.0)));
  EXPECT_EQ(p.settings.epsilon, 0.2);
  EXPECT_FALSE(p.settings.use_bias);
  EXPECT_EQ(error_of(p), "");
  EXPECT_THROW(Problem::uniform(Vector::Ones(2), 0.0, 0.1), ConfigError);
}

TEST(Problem, ValidationNamesTheField) {
  Problem p = Problem::uniform(Vector::Ones(3), 1.0, 0.1);
  p.settings.epsilon = -1;
  EXPECT_NE(error_of(p).find("svr.epsilon"), std::string::npos);
  p = Problem::uniform(Vector::Ones(3), 1.0, 0.1);
  p.box(1) = 0;
  EXPECT_NE(error_of(p).find("svr.C"), std::string::npos);
  p = Problem::uniform(Vector::Ones(3), 1.0, 0.1);
  p.bias_coef(2) = -0.5;
  EXPECT_NE(error_of(p).find("bias coefficient"), std::string::npos);
  p = Problem::uniform(Vector::Ones(3), 1.0, 0.1);
  p.target(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(p).find("target[0]"), std::string::npos);
  p = Problem::uniform(Vector::Ones(3), 1.0, 0.1);
  p.box.resize(2);
  EXPECT_NE(error_of(p).find("one entry per sample"), std::string::npos);
  EXPECT_NE(error_of(Problem{}).find("empty"), std::string::npos);
}

TEST(Settings, DefaultsAndChecks) {
  EXPECT_EQ(ProblemSettings{}.epsilon, 0.01);
  EXPECT_TRUE(ProblemSettings{}.use_bias);
  EXPECT_EQ(SmoSettings{}.tolerance, 1e-3);
  EXPECT_EQ(SmoSettings{}.cache_bytes, 100u << 20);
  EXPECT_EQ(IncrementalSettings{}.refactor_every, 200);
  SmoSettings s;
  s.tolerance = 0;
  EXPECT_THROW(s.validate(), ConfigError);
  IncrementalSettings i;
  i.refactor_every = 0;
  EXPECT_THROW(i.validate(), ConfigError);
  ProblemSettings ps;
  ps.epsilon = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ps.validate(), ConfigError);
}

}  // namespace
}  // namespace apibrm::svr
