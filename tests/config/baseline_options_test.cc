// config/baseline_options.h: experiment.algorithm with its methods, the lspi.* settings reaching
// their struct, and the default architectures (sizes of the header's table, Lagoudakis & Parr's
// pendulum grid exactly).
#include <gtest/gtest.h>

#include <numbers>

#include "config/baseline_options.h"
#include "config/setup.h"
#include "core/error.h"

namespace apibrm {
namespace {

Config with(std::initializer_list<std::string> sets) {
  Config c = Config::defaults();
  for (const std::string& s : sets) c.set(s);
  return c;
}

TEST(BaselineOptions, AlgorithmAndMethod) {
  EXPECT_EQ(algorithm_of(Config::defaults()), Algorithm::api_brm);
  EXPECT_EQ(algorithm_of(with({"experiment.algorithm=lspi"})), Algorithm::lspi);
  EXPECT_EQ(algorithm_of(with({"experiment.algorithm=lsbrm"})), Algorithm::lsbrm);
  EXPECT_EQ(algorithm_of(with({"experiment.algorithm=fqi_extra_trees"})), Algorithm::fqi_extra_trees);
  EXPECT_THROW(algorithm_of(with({"experiment.algorithm=fqi_extra_trees", "experiment.method=online"})), ConfigError);
  EXPECT_EQ(algorithm_of(with({"experiment.algorithm=lspi", "experiment.method=online"})), Algorithm::lspi);
  EXPECT_EQ(algorithm_of(with({"experiment.algorithm=q_learning", "experiment.method=online"})), Algorithm::q_learning);
  EXPECT_THROW(algorithm_of(with({"experiment.algorithm=q_learning"})), ConfigError);  // offline
  EXPECT_THROW(algorithm_of(with({"experiment.algorithm=lsbrm", "experiment.method=online"})), ConfigError);
  EXPECT_EQ(algorithm_of(with({"experiment.algorithm=api_brm", "experiment.method=online"})), Algorithm::api_brm);
  EXPECT_THROW(algorithm_of(with({"experiment.algorithm=lspi", "experiment.method=growth"})), ConfigError);
  const QLearningSettings q = q_learning_settings(with({"q_learning.step_size=0.2", "q_learning.replay_size=0"}));
  EXPECT_EQ(q.step_size, 0.2);
  EXPECT_EQ(q.replay_size, 0);
  EXPECT_THROW(q_learning_settings(with({"q_learning.replay_updates=0"})), ConfigError);
  EXPECT_THROW(algorithm_of(with({"experiment.algorithm=dqn"})), ConfigError);
}

TEST(BaselineOptions, SettingsReachTheirStruct) {
  const LspiSettings s = lspi_settings(with({"lspi.lambda=0.5", "lspi.iterations=7", "lspi.tolerance=0.1"}), Algorithm::lsbrm);
  EXPECT_EQ(s.lambda, 0.5);
  EXPECT_EQ(s.max_iterations, 7);
  EXPECT_EQ(s.tolerance, 0.1);
  EXPECT_EQ(s.fit, LinearFit::bellman_residual);
  EXPECT_EQ(lspi_settings(Config::defaults(), Algorithm::lspi).lambda, LspiSettings{}.lambda);
  const FqiSettings f = fqi_settings(with({"fqi.iterations=9", "fqi.trees=4", "fqi.k=1", "fqi.n_min=5"}), 3);
  EXPECT_EQ(f.iterations, 9);
  EXPECT_EQ(f.trees.trees, 4);
  EXPECT_EQ(f.trees.k, 1);
  EXPECT_EQ(f.trees.n_min, 5);
  EXPECT_EQ(fqi_settings(Config::defaults(), 2).trees.trees, ExtraTreesSettings{}.trees);
  EXPECT_THROW(fqi_settings(with({"fqi.k=3"}), 2), ConfigError);
}

int weights(std::initializer_list<std::string> sets) {
  const Config c = with(sets);
  const Setup s = make_setup(c);
  return linear_basis(c, *s.domain).size();
}

TEST(BaselineOptions, DefaultArchitectures) {
  EXPECT_EQ(weights({}), 6);  // chain walk: 1, s, s² per action
  EXPECT_EQ(weights({"domain.name=inverted_pendulum"}), 30);
  EXPECT_EQ(weights({"domain.name=car_on_hill"}), 2 * 170);
  EXPECT_EQ(weights({"domain.name=cart_pole"}), 2 * 82);
  EXPECT_EQ(weights({"domain.name=bicycle_balance"}), 9 * 82);
  EXPECT_EQ(weights({"domain.name=bicycle_ride"}), 9 * 244);
  EXPECT_EQ(weights({"domain.name=inverted_pendulum", "lspi.rbf_low=[0]", "lspi.rbf_high=[1]", "lspi.rbf_counts=[4]",
                     "lspi.variables=[1]"}),
            3 * 5);
  EXPECT_EQ(weights({"domain.name=inverted_pendulum", "lspi.basis=grid"}), 3 * 9);  // one-hot cells of the 3 x 3 grid
  EXPECT_EQ(weights({"domain.name=car_on_hill", "lspi.basis=bilinear"}), 2 * 169);  // Busoniu et al.'s 13 x 13 nodes
  const Config c = with({"domain.name=inverted_pendulum"});
  const LinearBasis b = linear_basis(c, *make_setup(c).domain);
  const auto& g = dynamic_cast<const RbfGridBasis&>(b.state_basis());
  EXPECT_NEAR(g.centres()(0, 0), -std::numbers::pi / 4, 1e-15);
  EXPECT_EQ(g.centres()(0, 1), -1.0);
  EXPECT_EQ(g.widths()(0), 1.0);
  EXPECT_EQ(g.widths()(1), 1.0);
}

}  // namespace
}  // namespace apibrm
