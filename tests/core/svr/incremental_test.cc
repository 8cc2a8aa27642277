// Exact incremental SVR: random sequences of 1000 adds, removes and updates. After every operation
// the KKT conditions hold to 1e-8 (scaled by c_t and by max(1, ‖β‖∞); recomputed from the kernel, not
// from the solver's own margins), the objective equals a tight batch SMO solution of the same sample set to 1e-6
// relative, and β agrees to 1e-4 where the kernel is positive definite (predictions otherwise).
// Data: random points (RBF), chain-walk Bellman samples (a singular Bellman Gram matrix: only 32
// distinct transitions) and points on a coarse grid (many exact duplicates).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/error.h"

#include "core/domains/chain_walk/chain_walk.h"
#include "core/kernels/sample_stores.h"
#include "core/rl/q_function.h"
#include "core/svr/incremental.h"
#include "core/svr/kkt.h"
#include "core/svr/smo.h"

namespace apibrm {
namespace {

using svr::SampleId;

struct Live {
  double r, c, C;
};

// Dense kernel, problem and batch solution of the solver's current sample set.
struct Snapshot {
  Matrix k;
  svr::Problem p;
};

Snapshot snapshot(const svr::SampleKernel& store, const svr::IncrementalSvr& inc, const std::map<SampleId, Live>& live,
                  double eps, bool bias) {
  const auto& ids = inc.ids();
  const Index n = static_cast<Index>(ids.size());
  Snapshot s;
  s.k.resize(n, n);
  for (Index i = 0; i < n; ++i) store.column(ids[static_cast<size_t>(i)], ids, s.k.col(i).data());
  s.k = 0.5 * (s.k + s.k.transpose()).eval();
  s.p.target.resize(n);
  s.p.bias_coef.resize(n);
  s.p.box.resize(n);
  for (Index i = 0; i < n; ++i) {
    const Live& l = live.at(ids[static_cast<size_t>(i)]);
    s.p.target(i) = l.r;
    s.p.bias_coef(i) = l.c;
    s.p.box(i) = l.C;
  }
  s.p.settings.epsilon = eps;
  s.p.settings.use_bias = bias;
  return s;
}

struct Scenario {
  const char* name;
  int kind;  // 0 random points, 1 chain-walk Bellman samples, 2 grid with duplicates, 3 near-duplicates
  bool bias;
  bool per_sample;  // random c_t, C_t
  double eps;
  double C;
  int batch_every;  // compare with batch SMO every this many operations (KKT is checked after every one)
  bool pd;  // β well determined (positive definite, well-conditioned kernel): compare β, else K̃β
};

class IncrementalEqualsBatch : public ::testing::TestWithParam<Scenario> {};

TEST_P(IncrementalEqualsBatch, RandomOperationSequences) {
  const Scenario sc = GetParam();
  const unsigned seed = 17;
  SCOPED_TRACE(std::string(sc.name) + " seed " + std::to_string(seed));
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);

  PointSampleStore points(0.8);
  const ChainWalk cw;
  const StateActionMap map(cw);
  BellmanSampleStore bellman(StateActionRbf::isotropic(map.dim(), 1.0));
  const svr::SampleKernel& store = sc.kind == 1 ? static_cast<const svr::SampleKernel&>(bellman) : points;

  svr::ProblemSettings ps;
  ps.epsilon = sc.eps;
  ps.use_bias = sc.bias;
  svr::IncrementalSettings o;
  o.refactor_every = 50;
  svr::IncrementalSvr inc(store, ps, o);
  std::map<SampleId, Live> live;

  auto new_sample = [&](double& r, double& c) -> SampleId {
    if (sc.kind == 1) {
      const State s = cw.initial_state(rng);
      const Action a = static_cast<Action>(u(rng) < 0.5);
      const StepResult st = cw.step(s, a, rng);
      const Action next = static_cast<Action>(u(rng) < 0.5);  // frozen next-state action
      r = st.reward;
      const SampleId id = bellman.insert({{map(s, a), 1.0}, {map(st.next_state, next), -0.9}});
      c = bellman.bias_coefficient(id);
      return id;
    }
    Vector x(2);
    if (sc.kind == 2) x << std::floor(u(rng) * 3), std::floor(u(rng) * 3);
    else if (sc.kind == 3) x << std::floor(u(rng) * 3) + 1e-7 * normal(rng), std::floor(u(rng) * 3) + 1e-7 * normal(rng);
    else x << normal(rng), normal(rng);
    r = std::sin(x(0)) + 0.5 * x(1) + 0.1 * normal(rng);
    c = sc.per_sample ? (u(rng) < 0.3 ? 1.0 : 0.1) : 1.0;
    return points.insert(x);
  };
  auto bound = [&]() { return sc.per_sample ? sc.C * (1 + std::floor(u(rng) * 3)) : sc.C; };

  int checked = 0;
  for (int op = 0; op < 1000; ++op) {
    const double dice = u(rng);
    if (live.size() < 5 || (dice < 0.55 && live.size() < 60)) {
      double r, c;
      const SampleId id = new_sample(r, c);
      const double C = bound();
      inc.add(id, r, c, C);
      live[id] = {r, c, C};
    } else {
      auto it = live.begin();
      std::advance(it, static_cast<long>(u(rng) * static_cast<double>(live.size())));
      const SampleId id = it->first;
      if (dice < 0.80) {
        inc.remove(id);
        live.erase(it);
      } else if (dice < 0.87) {
        const double r = it->second.r + 0.3 * normal(rng);
        inc.update_target(id, r);
        it->second.r = r;
      } else if (dice < 0.94) {
        const double C = bound();
        inc.update_bound(id, C);
        it->second.C = C;
      } else {
        double r, c;
        const SampleId fresh = new_sample(r, c);
        const double C = bound();
        inc.replace(id, fresh, r, c, C);
        live.erase(it);
        live[fresh] = {r, c, C};
      }
    }
    ASSERT_EQ(inc.status(), svr::Status::converged) << "op " << op;
    ASSERT_EQ(static_cast<size_t>(inc.size()), live.size());
    const Snapshot s = snapshot(store, inc, live, sc.eps, sc.bias);
    const DenseKernelMatrix dk(s.k);
    const svr::KktReport rep = svr::check_kkt(dk, s.p, inc.betas(), inc.bias());
    // Scaled: the margins are sums of terms of size |β|·K̃, so rounding grows with ‖β‖∞ (C up to 1000 here).
    const double scale = std::max(1.0, inc.betas().cwiseAbs().maxCoeff());
    ASSERT_LT(rep.max_violation, 1e-8 * scale) << "op " << op << " n " << inc.size();
    ASSERT_LT(rep.equality, 1e-9 * std::max(1.0, s.p.box.sum()));
    ASSERT_LE(rep.box, 1e-12);
    if (op % sc.batch_every == 0 || op > 995) {
      svr::SmoSettings so;
      so.tolerance = 1e-11;
      const svr::Solution batch = svr::solve_smo(dk, s.p, so);
      ASSERT_EQ(batch.info.status, svr::Status::converged);
      ASSERT_NEAR(rep.objective, batch.info.objective, 1e-6 * std::max(1.0, std::abs(batch.info.objective))) << "op " << op;
      if (sc.pd) {
        ASSERT_LT((inc.betas() - batch.beta).cwiseAbs().maxCoeff(), 1e-4) << "op " << op;
      } else {
        ASSERT_LT((s.k * (inc.betas() - batch.beta)).cwiseAbs().maxCoeff(), 1e-4) << "op " << op;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 1000 / sc.batch_every);
  EXPECT_GT(inc.cache_hits(), 0u) << "columns of samples leaving S are reused from the LRU cache";
  // Removing every sample returns the empty solution.
  for (const auto& [id, l] : live) inc.remove(id);
  EXPECT_EQ(inc.size(), 0);
  EXPECT_EQ(inc.bias(), 0.0);
  EXPECT_EQ(inc.info().objective, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, IncrementalEqualsBatch,
    ::testing::Values(Scenario{"random_bias", 0, true, false, 0.05, 1.0, 5, true},
                      Scenario{"random_per_sample_c_and_C", 0, true, true, 0.05, 1.0, 5, true},
                      Scenario{"random_no_bias", 0, false, true, 0.05, 1.0, 5, true},
                      Scenario{"random_eps_zero", 0, true, false, 0.0, 2.0, 5, true},
                      // C = 1000: β is ill-determined (small Gram eigenvalues), so compare K̃β instead.
                      Scenario{"random_large_C", 0, true, false, 0.02, 1e3, 25, false},
                      Scenario{"random_tiny_C", 0, true, true, 0.05, 1e-4, 5, true},
                      Scenario{"chain_walk_bellman", 1, true, false, 0.01, 1.0, 5, false},
                      Scenario{"grid_duplicates", 2, true, true, 0.05, 1.0, 5, false},
                      Scenario{"grid_near_duplicates", 3, true, false, 0.05, 1.0, 5, false}),
    [](const ::testing::TestParamInfo<Scenario>& info) { return std::string(info.param.name); });

TEST(IncrementalSvr, WarmStartFromBatchThenIncremental) {
  PointSampleStore points(0.8);
  Rng rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<SampleId> ids;
  const int n = 120;
  Vector r(n);
  for (int i = 0; i < n; ++i) {
    Vector x(2);
    x << normal(rng), normal(rng);
    ids.push_back(points.insert(x));
    r(i) = std::sin(x(0)) + 0.1 * normal(rng);
  }
  Matrix k(n, n);
  for (int i = 0; i < n; ++i) points.column(ids[static_cast<size_t>(i)], ids, k.col(i).data());
  const svr::Problem p = svr::Problem::uniform(r, 1.0, 0.05);
  svr::SmoSettings so;
  so.tolerance = 1e-3;
  const svr::Solution loose = svr::solve_smo(DenseKernelMatrix(k), p, so);
  svr::ProblemSettings o;
  o.epsilon = 0.05;
  svr::IncrementalSvr inc(points, o);
  EXPECT_THROW(inc.load(ids, p.target, p.bias_coef, p.box, loose.beta, loose.bias), std::logic_error);  // refused, not mis-repaired
  EXPECT_EQ(inc.size(), 0);
  so.tolerance = 1e-9;
  const svr::Solution batch = svr::solve_smo(DenseKernelMatrix(k), p, so);
  inc.load(ids, p.target, p.bias_coef, p.box, batch.beta, batch.bias);
  EXPECT_EQ(inc.size(), n);
  so.tolerance = 1e-11;
  const svr::Solution tight = svr::solve_smo(DenseKernelMatrix(k), p, so);
  const svr::KktReport rep = svr::check_kkt(DenseKernelMatrix(k), p, inc.betas(), inc.bias());
  EXPECT_LT(rep.max_violation, 1e-8);
  EXPECT_NEAR(rep.objective, tight.info.objective, 1e-9 * std::abs(tight.info.objective));
  EXPECT_LT((inc.betas() - tight.beta).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_GT(inc.memory_bytes(), 0u);
  // And it goes on exactly: add a sample.
  Vector x(2);
  x << 0.1, -0.2;
  const SampleId extra = points.insert(x);
  inc.add(extra, 0.3, 1.0, 1.0);
  EXPECT_LT(inc.info().kkt_violation, 1e-8);
}

// solution() is the batch solver's Solution: same β (in the order of ids()), b, sets and objective.
TEST(IncrementalSvr, SolutionHasTheBatchSolversShape) {
  PointSampleStore points(0.5);
  Rng rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  const Index n = 40;
  svr::ProblemSettings ps;
  ps.epsilon = 0.05;
  svr::IncrementalSvr inc(points, ps);
  std::vector<SampleId> ids;
  Vector r(n);
  for (Index t = 0; t < n; ++t) {
    Vector x(2);
    x << g(rng), g(rng);
    ids.push_back(points.insert(x));
    r(t) = std::sin(x(0)) + 0.3 * x(1) + 0.1 * g(rng);
    inc.add(ids.back(), r(t), 1.0, 1.0);
  }
  Matrix k(n, n);
  for (Index t = 0; t < n; ++t) points.column(ids[static_cast<size_t>(t)], ids, k.col(t).data());
  svr::SmoSettings so;
  so.tolerance = 1e-10;
  const svr::Solution batch = svr::solve_smo(DenseKernelMatrix(k), svr::Problem::uniform(r, 1.0, 0.05), so);
  const svr::Solution s = inc.solution();
  ASSERT_EQ(s.beta.size(), n);
  ASSERT_EQ(s.sets.size(), static_cast<size_t>(n));
  EXPECT_LE((s.beta - batch.beta).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(s.bias, batch.bias, 1e-6);
  EXPECT_NEAR(s.info.objective, batch.info.objective, 1e-8);
  EXPECT_EQ(s.info.n_margin + s.info.n_error + s.info.n_remaining, n);
  for (Index t = 0; t < n; ++t) {
    EXPECT_EQ(s.sets[static_cast<size_t>(t)], inc.set(ids[static_cast<size_t>(t)]));
    EXPECT_EQ(s.beta(t), inc.beta(ids[static_cast<size_t>(t)]));
  }
}

TEST(IncrementalSvr, FirstSampleAndRepair) {
  PointSampleStore points(1.0);
  svr::ProblemSettings o;
  o.epsilon = 0.1;
  svr::IncrementalSvr inc(points, o);
  Vector x(1);
  x << 0.3;
  const SampleId a = points.insert(x);
  inc.add(a, 2.0, 1.0, 1.0);  // with bias and nothing else: b absorbs it, β = 0
  EXPECT_EQ(inc.beta(a), 0.0);
  EXPECT_NEAR(std::abs(inc.margin(a)), 0.1, 1e-15);
  EXPECT_EQ(inc.repair(), 0);
  EXPECT_THROW(inc.add(a, 1.0, 1.0, 1.0), std::logic_error);       // a known id: misuse of the API
  EXPECT_THROW(inc.add(points.insert(x), 1.0, 1.0, 0.0), ConfigError);  // C = 0: a bad value
}

// An unknown id is the same misuse of the API for every method that takes one: std::out_of_range
// (a std::logic_error, exit 1 "internal error"), never ConfigError (exit 2, the user's input).
TEST(IncrementalSvr, UnknownIdIsOneExceptionType) {
  PointSampleStore points(1.0);
  svr::IncrementalSvr inc(points, svr::ProblemSettings{});
  Vector x(1);
  x << 0.3;
  inc.add(points.insert(x), 1.0, 1.0, 1.0);
  const SampleId unknown = 12345;
  EXPECT_THROW(inc.remove(unknown), std::out_of_range);
  EXPECT_THROW(inc.update_target(unknown, 1.0), std::out_of_range);
  EXPECT_THROW(inc.update_bound(unknown, 1.0), std::out_of_range);
  EXPECT_THROW(inc.replace(unknown, points.insert(x), 1.0, 1.0, 1.0), std::out_of_range);
  EXPECT_THROW((void)inc.beta(unknown), std::out_of_range);
  EXPECT_THROW((void)inc.margin(unknown), std::out_of_range);
  EXPECT_THROW((void)inc.set(unknown), std::out_of_range);
  EXPECT_EQ(inc.size(), 1);  // nothing changed
}

// An operation stopped by the path-step limit reports max_iter and leaves every sample in a settled
// set, as the numerical-failure branch does: R holds exactly the samples with β = 0 (a sample left
// in the transient moving state is reported as R whatever its β). Checked after every operation.
TEST(IncrementalSvr, IterationLimitLeavesEverySampleSettled) {
  PointSampleStore points(0.5);
  svr::ProblemSettings o;
  o.epsilon = 0.01;
  svr::IncrementalSettings limited;
  limited.max_path_steps = 1;
  svr::IncrementalSvr inc(points, o, limited);
  Rng rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int stopped = 0;
  for (int t = 0; t < 30; ++t) {
    Vector x(1);
    x << u(rng);
    const double target = 3.0 * x(0) * x(0) + u(rng);
    const long steps = inc.steps();
    inc.add(points.insert(x), target, 1.0, 10.0);
    stopped += inc.steps() - steps == 1 && inc.status() == svr::Status::max_iter;
    for (const SampleId id : inc.ids())
      if (inc.set(id) == svr::SvSet::remaining) {
        EXPECT_EQ(inc.beta(id), 0.0) << "sample " << id << " after add " << t;
      }
  }
  EXPECT_GT(stopped, 0) << "one path segment per operation should not always have been enough";
}

}  // namespace
}  // namespace apibrm
