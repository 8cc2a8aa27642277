// Known answers for the low-rank online solver (core/svr/low_rank_svr.h) on Bellman samples:
//   - when every point becomes a landmark (tolerance tiny, rank large) its Q̂ is the primal
//     finite-Newton solution on the Bellman kernel K̃ (primal_newton.h), samples added one policy
//     period at a time with replaced samples and changed boxes on the way;
//   - with fewer landmarks its predictions approach the exact ones as m grows;
//   - its kernel expansion on the landmarks is the function its coordinates give;
//   - a solver restored from a checkpoint continues bit for bit;
//   - with online.landmarks = "reselect" a basis capped on early data follows the data that come later.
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

// The stream with its first n_early samples' s in [−1, −0.5] and the others' in [0.5, 1] (the
// next points moved alike): data that move on after the cap binds.
Stream drifting(int n, int n_early, unsigned seed) {
  Stream s = stream(n, seed);
  for (size_t t = 0; t < s.terms.size(); ++t)
    for (auto& [z, coef] : s.terms[t]) z(0) = (static_cast<int>(t) < n_early ? -0.75 : 0.75) + 0.25 * z(0);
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

// Samples [from, to) of the stream fed to the solver, settling after every tenth.
void feed_range(svr::LowRankSvr& solver, BellmanSampleStore& store, const Stream& s, Index from, Index to) {
  for (Index t = from; t < to; ++t) {
    solver.add(store.insert(s.terms[static_cast<size_t>(t)]), s.r(t), s.c(t), s.C(t));
    if (t % 10 == 9) solver.settle();
  }
}

// b (constructed on the empty store_b) restored from a checkpoint of a and its store.
void restore_into(const svr::LowRankSvr& a, const BellmanSampleStore& store_a, svr::LowRankSvr& b, BellmanSampleStore& store_b) {
  ArchiveWriter w;
  store_a.save(w);
  a.save(w);
  const std::string bytes = w.bytes();
  ArchiveReader r(bytes, "test");
  store_b.restore(r);
  b.restore(r);
  r.finish();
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
  svr::LowRankSvr a(store_a, problem(), settings(30, 1e-4, 0.03)), b(store_b, problem(), settings(30, 1e-4, 0.03));
  feed_range(a, store_a, s, 0, 30);
  a.settle();
  restore_into(a, store_a, b, store_b);
  feed_range(a, store_a, s, 30, 60);
  feed_range(b, store_b, s, 30, 60);
  const Vector ba = a.betas(), bb = b.betas();
  ASSERT_EQ(ba.size(), bb.size());
  for (Index t = 0; t < ba.size(); ++t) EXPECT_EQ(ba(t), bb(t));
  EXPECT_EQ(a.bias(), b.bias());
  EXPECT_EQ(q_at(a, k, test_points().row(3).transpose()), q_at(b, k, test_points().row(3).transpose()));
}

// The largest landmark s, and max |Q̂ − Q̂_exact| at the test points with s ≥ 0.5.
std::pair<double, double> late_fit(svr::LandmarkRule rule, const Stream& s, const StateActionRbf& k) {
  BellmanSampleStore store(k);
  svr::LowRankSettings ls = settings(12, 1e-9, 0.03);
  ls.landmarks = rule;
  svr::LowRankSvr solver(store, problem(), ls);
  const auto ids = feed(solver, store, s);
  EXPECT_EQ(solver.info().status, svr::Status::converged);
  EXPECT_EQ(solver.rank(), 12);
  Matrix pts;
  Vector alpha;
  solver.expansion(pts, alpha);
  const Matrix x = test_points().bottomRows(6);  // s = 0.5 … 1
  const Vector ref = exact_q(store, ids, s, 0.03, x);
  double err = 0;
  for (Index i = 0; i < x.rows(); ++i) err = std::max(err, std::abs(q_at(solver, k, x.row(i).transpose()) - ref(i)));
  return {pts.col(0).maxCoeff(), err};
}

TEST(LowRankSvr, ReselectedLandmarksFollowDataThatMoveOn) {
  const StateActionRbf k = StateActionRbf::isotropic(2, 0.5);
  const Stream s = drifting(300, 60, 5);  // the cap of 12 binds within the first 60 samples
  const auto [arrival_max, arrival_err] = late_fit(svr::LandmarkRule::arrival, s, k);
  const auto [reselect_max, reselect_err] = late_fit(svr::LandmarkRule::reselect, s, k);
  EXPECT_LT(arrival_max, -0.4);   // every landmark from the early data
  EXPECT_GT(reselect_max, 0.4);   // reselected over all the samples' points
  EXPECT_LT(reselect_err, 0.25 * arrival_err) << arrival_err;
}

TEST(LowRankSvr, AReselectingSolverRestoredContinuesBitForBit) {
  const StateActionRbf k = StateActionRbf::isotropic(2, 0.5);
  const Stream s = drifting(200, 40, 6);
  svr::LowRankSettings ls = settings(10, 1e-9, 0.03);
  ls.landmarks = svr::LandmarkRule::reselect;
  BellmanSampleStore store_a(k), store_b(k);
  svr::LowRankSvr a(store_a, problem(), ls), b(store_b, problem(), ls);
  feed_range(a, store_a, s, 0, 50);  // the cap binds; the first reselection is due at twice the arrivals then
  restore_into(a, store_a, b, store_b);
  feed_range(a, store_a, s, 50, 200);
  feed_range(b, store_b, s, 50, 200);
  Matrix pa, pb;
  Vector aa, ab;
  a.expansion(pa, aa);
  b.expansion(pb, ab);
  EXPECT_GT(pa.col(0).maxCoeff(), 0.4);  // a reselection happened after the checkpoint
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(aa, ab);
  EXPECT_EQ(a.bias(), b.bias());
}

}  // namespace
}  // namespace apibrm
