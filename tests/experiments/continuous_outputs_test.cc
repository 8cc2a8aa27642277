// The tables of a continuous online run: policy_grid / q_grid / v_grid agree with Q̂ on every grid
// state, the snapshot file names, trials.csv rows, and the greedy trajectory (stops at a terminal
// state, ends with the last state, the car reaching the top flags the goal).
#include <gtest/gtest.h>

#include <sstream>

#include "core/domains/registry.h"
#include "core/rl/evaluation.h"
#include "experiments/continuous_outputs.h"

namespace apibrm::experiments {
namespace {

// Q(s, a) = a · s₀ + s₁: greedy picks the last action when s₀ > 0, the first otherwise.
class LinearQ final : public QFunction {
 public:
  explicit LinearQ(int na) : na_(na) {}
  Vector values(const State& s) const override {
    Vector q(na_);
    for (int a = 0; a < na_; ++a) q(a) = a * s(0) + s(1);
    return q;
  }

 private:
  int na_;
};

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    out.push_back(cells);
  }
  return out;
}

TEST(ContinuousOutputs, GridTablesAgreeWithQ) {
  const auto d = make_domain("car_on_hill");
  const LinearQ q(2);
  const auto grid = state_grid({-1, -3}, {1, 3}, {5, 3});
  const auto pg = rows(policy_grid_csv(*d, q, grid)), qg = rows(q_grid_csv(*d, q, grid)), vg = rows(v_grid_csv(*d, q, grid));
  ASSERT_EQ(pg.size(), grid.size() + 1);
  EXPECT_EQ(pg[0], (std::vector<std::string>{"p", "p_dot", "greedy", "v"}));
  EXPECT_EQ(qg[0].size(), 4u);
  EXPECT_EQ(vg[0], (std::vector<std::string>{"p", "p_dot", "v", "greedy"}));
  for (size_t i = 0; i < grid.size(); ++i) {
    const Vector v = q.values(grid[i]);
    const int greedy = v(1) > v(0) ? 1 : 0;
    EXPECT_EQ(std::stoi(pg[i + 1][2]), greedy);
    EXPECT_NEAR(std::stod(pg[i + 1][3]), v.maxCoeff(), 1e-9);
    EXPECT_NEAR(std::stod(qg[i + 1][2]), v(0), 1e-9);
    EXPECT_NEAR(std::stod(qg[i + 1][3]), v(1), 1e-9);
    EXPECT_EQ(vg[i + 1][2], pg[i + 1][3]);
    EXPECT_NEAR(std::stod(pg[i + 1][0]), grid[i](0), 1e-9);
  }
}

TEST(ContinuousOutputs, SnapshotNames) {
  EXPECT_EQ(policy_grid_name(10.0), "policy_grid_10.csv");
  EXPECT_EQ(policy_grid_name(500.0000000001), "policy_grid_500.csv");
  EXPECT_EQ(policy_grid_name(2.5), "policy_grid_2.5.csv");
}

TEST(ContinuousOutputs, TrialsRows) {
  const auto d = make_domain("inverted_pendulum");
  TrialsTable t(*d);
  State s(2);
  s << 0.1, -0.2;
  t.add({1, 0, &s, 2, 0.0, false, 1.0});
  t.add({2, 0, &s, 0, -1.0, true, 0.5});
  const auto r = rows(t.str());
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], (std::vector<std::string>{"step", "sim_time_s", "episode", "theta", "theta_dot", "action", "reward",
                                            "terminal", "exploration"}));
  EXPECT_EQ(r[2][1], "0.1");  // the second action is taken 0.1 s in
  EXPECT_EQ(r[2][7], "1");
}

TEST(ContinuousOutputs, TrajectoryStopsAtTheGoal) {
  const auto d = make_domain("car_on_hill");
  Rng rng(1);
  // Q favours +4 everywhere (s₀ > 0): from (0.9, 2) the car reaches the top in one or two steps.
  State s0(2);
  s0 << 0.9, 2.0;
  const TrajectoryResult tr = greedy_trajectory(*d, LinearQ(2), s0, 100, rng);
  EXPECT_TRUE(tr.terminal);
  EXPECT_TRUE(tr.goal);
  EXPECT_GT(tr.discounted_return, 0.0);
  const auto r = rows(tr.csv);
  ASSERT_EQ(r.size(), static_cast<size_t>(tr.steps) + 2);  // header, one row per step, the last state
  EXPECT_EQ(r[r.size() - 2][6], "1");                     // goal column of the last step
  EXPECT_GT(std::stod(r.back()[2]), 1.0);                 // the last state is past the top
  // Without a terminal state the cap ends it.
  const TrajectoryResult capped = greedy_trajectory(*make_domain("inverted_pendulum", {{"noise", 0.0}}), LinearQ(3), State::Zero(2), 7, rng);
  EXPECT_EQ(capped.steps, 7);
  EXPECT_FALSE(capped.terminal);
}

}  // namespace
}  // namespace apibrm::experiments
