// Known answers for the low-rank online solver (core/svr/low_rank_svr.h) on Bellman samples:
//   - when every point becomes a landmark (tolerance tiny, rank large) its Q̂ is the primal
//     finite-Newton solution on the Bellman kernel K̃ (primal_newton.h), samples added one policy
//     period at a time with replaced samples and changed boxes on the way;
//   - with fewer landmarks its predictions approach the exact ones as m grows;
//   - its kernel expansion on the landmarks is the function its coordinates give;
//   - a solver restored from a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "core/kernels/sample_stores.h"
#include "core/svr/low_rank_svr.h"
#include "core/svr/primal_newton.h"

namespace apibrm {
namespace {

struct Stream {
  std::vector<std::vector<std::pair<Vector, double>>> terms;
  Vector r, c, C;
};

// Transitions of a smooth 2-D system: z = (s, a), next point (s', a'), γ = 0.9, every fifth terminal.
Stream stream(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Stream s;
  s.r.resize(n);
  s.c.resize(n);
  s.C.resize(n);
  for (int t = 0; t < n; ++t) {
    Vector z(2), z2(2);
    z << u(rng), std::round(1.5 * u(rng));
    z2 << 0.9 * z(0) + 0.1 * z(1), std::round(1.5 * u(rng));
    const bool terminal = t % 5 == 0;
    s.terms.push_back(terminal ? std::vector<std::pair<Vector, double>>{{z, 1.0}}
                               : std::vector<std::pair<Vector, double>>{{z, 1.0}, {z2, -0.9}});
    s.r(t) = -z(0) * z(0) + 0.1 * u(rng);
    s.c(t) = terminal ? 1.0 : 0.1;
    s.C(t) = 2.0;
  }
  return s;
}

svr::LowRankSettings settings(long rank, double tol, double delta) {
  svr::LowRankSettings s;
  s.rank = rank;
  s.pivot_tolerance = tol;
  s.primal.delta = delta;
  s.primal.tolerance = 1e-11;
  return s;
}

svr::ProblemSettings problem() {
  svr::ProblemSettings p;
  p.epsilon = 0.02;
  return p;
}

// Feeds the stream in periods of 10, settling after each; returns the sample ids.
std::vector<svr::SampleId> feed(svr::LowRankSvr& solver, BellmanSampleStore& store, const Stream& s) {
  std::vector<svr::SampleId> ids;
  for (Index t = 0; t < s.r.size(); ++t) {
    ids.push_back(store.insert(s.terms[static_cast<size_t>(t)]));
    solver.add(ids.back(), s.r(t), s.c(t), s.C(t));
    if (t % 10 == 9) solver.settle();
  }
  solver.settle();
  return ids;
}

// Q̂ at z from the solver's own expansion.
double q_at(const svr::LowRankSvr& solver, const StateActionRbf& k, const Vector& z) {
  Matrix pts;
  Vector alpha;
  EXPECT_TRUE(solver.expansion(pts, alpha));
  Vector row(pts.rows());
  k.row(z, pts, row);
  return alpha.dot(row) + solver.bias();
}

// The exact primal on the Bellman kernel of the solver's samples; returns Q̂ at the test points.
Vector exact_q(const BellmanSampleStore& store, const std::vector<svr::SampleId>& ids, const Stream& s, double delta,
               const Matrix& test) {
  const Index n = static_cast<Index>(ids.size());
  Matrix k(n, n);
  for (Index t = 0; t < n; ++t) store.column(ids[static_cast<size_t>(t)], ids, k.col(t).data());
  svr::Problem p;
  p.target = s.r;
  p.bias_coef = s.c;
  p.box = s.C;
  p.settings = problem();
  svr::PrimalSettings ps;
  ps.delta = delta;
  ps.tolerance = 1e-11;
  const svr::Solution sol = svr::solve_primal_newton(DenseKernelMatrix(0.5 * (k + k.transpose())), p, ps);
  EXPECT_EQ(sol.info.status, svr::Status::converged);
  Vector q(test.rows());
  for (Index i = 0; i < test.rows(); ++i) q(i) = store.q_value(test.row(i).transpose(), ids, sol.beta, sol.bias);
  return q;
}

Matrix test_points() {
  Matrix x(21, 2);
  for (int i = 0; i < 21; ++i) x.row(i) << -1.0 + 0.1 * i, (i % 3) - 1.0;
  return x;
}

TEST(LowRankSvr, WithEveryPointALandmarkItIsTheExactPrimal) {
  const StateActionRbf k = StateActionRbf::isotropic(2, 1.5);
  const Stream s = stream(80, 1);
  BellmanSampleStore store(k);
  svr::LowRankSvr solver(store, problem(), settings(10000, 1e-9, 0.03));
  const auto ids = feed(solver, store, s);
  EXPECT_EQ(solver.info().status, svr::Status::converged);
  EXPECT_EQ(solver.size(), 80);
  const Matrix x = test_points();
  const Vector ref = exact_q(store, ids, s, 0.03, x);
  for (Index i = 0; i < x.rows(); ++i) EXPECT_NEAR(q_at(solver, k, x.row(i).transpose()), ref(i), 1e-6) << i;
}

TEST(LowRankSvr, ReplacedSamplesAndBoxesAreFollowed) {
  const StateActionRbf k = StateActionRbf::isotropic(2, 1.5);
  Stream s = stream(40, 2);
  BellmanSampleStore store(k);
  svr::LowRankSvr solver(store, problem(), settings(10000, 1e-9, 0.03));
  auto ids = feed(solver, store, s);
  // A merged (s, a) (eq. 3.74): sample 3 replaced by a new expansion, sample 7's box doubled; one
  // change before a settle, one pending change replaced again.
  s.terms[3] = {{s.terms[3][0].first, 1.0}};
  s.r(3) += 0.3;
  s.c(3) = 1.0;
  const svr::SampleId fresh = store.insert(s.terms[3]);
  solver.replace(ids[3], fresh, s.r(3), s.c(3), s.C(3));
  store.erase(ids[3]);
  ids[3] = fresh;
  s.C(7) = 4.0;
  solver.update_bound(ids[7], 4.0);
  solver.settle();
  const Matrix x = test_points();
  const Vector ref = exact_q(store, ids, s, 0.03, x);
  for (Index i = 0; i < x.rows(); ++i) EXPECT_NEAR(q_at(solver, k, x.row(i).transpose()), ref(i), 1e-6) << i;
  EXPECT_EQ(solver.ids(), ids);
}

TEST(LowRankSvr, FewerLandmarksApproachTheExactAsTheRankGrows) {
  const StateActionRbf k = StateActionRbf::isotropic(2, 1.5);
  const Stream s = stream(150, 3);
  const Matrix x = test_points();
  double previous = 1e300;
  for (const long rank : {4, 8, 16, 32}) {  // the points have 35 landmarks above 1e-9
    BellmanSampleStore store(k);
    svr::LowRankSvr solver(store, problem(), settings(rank, 1e-9, 0.03));
    const auto ids = feed(solver, store, s);
    EXPECT_EQ(solver.rank(), rank);
    const Vector ref = exact_q(store, ids, s, 0.03, x);
    double err = 0;
    for (Index i = 0; i < x.rows(); ++i) err = std::max(err, std::abs(q_at(solver, k, x.row(i).transpose()) - ref(i)));
    EXPECT_LT(err, previous * 1.0001) << rank;
    previous = err;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(LowRankSvr, ARestoredSolverContinuesBitForBit) {
  const StateActionRbf k = StateActionRbf::isotropic(2, 1.5);
  const Stream s = stream(60, 4);
  BellmanSampleStore store_a(k), store_b(k);
  svr::LowRankSvr a(store_a, problem(), settings(30, 1e-4, 0.03));
  Stream first = s;
  first.terms.resize(30);
  first.r.conservativeResize(30);
  first.c.conservativeResize(30);
  first.C.conservativeResize(30);
  feed(a, store_a, first);
  ArchiveWriter w;
  store_a.save(w);
  a.save(w);
  const std::string bytes = w.bytes();
  ArchiveReader r(bytes, "test");
  store_b.restore(r);
  svr::LowRankSvr b(store_b, problem(), settings(30, 1e-4, 0.03));
  b.restore(r);
  r.finish();
  for (auto [solver, store] : {std::pair{&a, &store_a}, std::pair{&b, &store_b}}) {
    for (Index t = 30; t < 60; ++t) {
      solver->add(store->insert(s.terms[static_cast<size_t>(t)]), s.r(t), s.c(t), s.C(t));
      if (t % 10 == 9) solver->settle();
    }
  }
  const Vector ba = a.betas(), bb = b.betas();
  ASSERT_EQ(ba.size(), bb.size());
  for (Index t = 0; t < ba.size(); ++t) EXPECT_EQ(ba(t), bb(t));
  EXPECT_EQ(a.bias(), b.bias());
  EXPECT_EQ(q_at(a, k, test_points().row(3).transpose()), q_at(b, k, test_points().row(3).transpose()));
}

}  // namespace
}  // namespace apibrm
