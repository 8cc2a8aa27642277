// The tolerance solver (decomposition.h) against known answers: after settle() the KKT conditions
// hold to the stated tolerance when recomputed from the kernel (not from the solver's own f), the
// objective is within the tolerance's reach of a tight batch SMO solution of the same samples, and
// it stays there through adds, bound updates, replacements and removals (Σ c_t β_t = 0 kept). The
// SMO warm start (smo.h) reaches the cold start's optimum, and from the optimum takes no step.
#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "core/kernels/sample_stores.h"
#include "core/svr/decomposition.h"
#include "core/svr/kkt.h"
#include "core/svr/smo.h"

namespace apibrm {
namespace {

using svr::SampleId;

// Plain ε-SVR samples on random 3-D points, c_t drawn in [0.2, 1], C_t = 1.
struct Data {
  PointSampleStore store{0.5};
  std::vector<SampleId> ids;
  std::vector<double> r, c;
  std::mt19937_64 rng{7};
  SampleId add_point() {
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0.2, 1.0);
    Vector x(3);
    for (Index i = 0; i < 3; ++i) x(i) = g(rng);
    const SampleId id = store.insert(x);
    ids.push_back(id);
    r.push_back(std::sin(x(0)) + 0.5 * x(1) + 0.1 * g(rng));
    c.push_back(u(rng));
    return id;
  }
};

svr::Problem problem_of(const Data& d, const svr::DecompositionSvr& s, const std::vector<double>& boxes, bool bias) {
  const Index n = s.size();
  svr::Problem p;
  p.target.resize(n);
  p.bias_coef.resize(n);
  p.box.resize(n);
  for (Index t = 0; t < n; ++t) {
    const auto k = static_cast<size_t>(std::find(d.ids.begin(), d.ids.end(), s.ids()[static_cast<size_t>(t)]) - d.ids.begin());
    p.target(t) = d.r[k];
    p.bias_coef(t) = d.c[k];
    p.box(t) = boxes[k];
  }
  p.settings.epsilon = 0.05;
  p.settings.use_bias = bias;
  return p;
}

Matrix gram(const svr::SampleKernel& k, const std::vector<SampleId>& ids) {
  Matrix m(static_cast<Index>(ids.size()), static_cast<Index>(ids.size()));
  for (size_t j = 0; j < ids.size(); ++j) k.column(ids[j], ids, m.col(static_cast<Index>(j)).data());
  return m;
}

// KKT to the tolerance from the kernel, and the objective close to the tight batch optimum.
void expect_solved(const Data& d, const svr::DecompositionSvr& s, const std::vector<double>& boxes, bool bias, double tol) {
  const svr::Problem p = problem_of(d, s, boxes, bias);
  const DenseKernelMatrix k(gram(d.store, s.ids()));
  const svr::KktReport rep = svr::check_kkt(k, p, s.betas(), s.bias());
  EXPECT_LT(rep.dual_gap, tol);
  EXPECT_LT(rep.equality, 1e-10);
  EXPECT_LE(rep.box, 0.0);
  EXPECT_NEAR(s.info().dual_gap, rep.dual_gap, 1e-9);  // the maintained f is the kernel's
  svr::SmoSettings tight;
  tight.tolerance = 1e-10;
  const svr::Solution best = svr::solve_smo(k, p, tight);
  EXPECT_GE(rep.objective, best.info.objective - 1e-9);
  EXPECT_LT(rep.objective - best.info.objective, tol * p.box.sum());
}

TEST(DecompositionSvr, SettlesToTheToleranceAfterEveryBatchOfAdds) {
  for (bool bias : {true, false}) {
    Data d;
    svr::DecompositionSettings o;
    o.tolerance = 1e-4;
    o.max_working = 40;  // several working sets per settle
    svr::DecompositionSvr s(d.store, {0.05, bias}, o);
    std::vector<double> boxes;
    for (int batch = 0; batch < 6; ++batch) {
      for (int k = 0; k < 25; ++k) {
        const SampleId id = d.add_point();
        boxes.push_back(1.0);
        s.add(id, d.r.back(), d.c.back(), 1.0);
      }
      s.settle();
      EXPECT_EQ(s.info().status, svr::Status::converged);
      expect_solved(d, s, boxes, bias, o.tolerance);
    }
  }
}

TEST(DecompositionSvr, BoundUpdatesReplacementsAndRemovalsKeepTheProblemSolved) {
  Data d;
  svr::DecompositionSettings o;
  o.tolerance = 1e-5;
  svr::DecompositionSvr s(d.store, {0.05, true}, o);
  std::vector<double> boxes;
  for (int k = 0; k < 80; ++k) {
    const SampleId id = d.add_point();
    s.add(id, d.r.back(), d.c.back(), 0.2);
    boxes.push_back(0.2);
  }
  s.settle();
  expect_solved(d, s, boxes, true, o.tolerance);
  // Shrink the boxes of the samples at their bounds: their β must move back inside.
  for (size_t k = 0; k < 80; k += 3) {
    boxes[k] = 0.05;
    s.update_bound(d.ids[k], 0.05);
  }
  s.settle();
  expect_solved(d, s, boxes, true, o.tolerance);
  // Replace a third of the samples by new points (β handed over), remove a few.
  for (size_t k = 1; k < 80; k += 3) {
    const SampleId old = d.ids[k];
    const SampleId fresh = d.add_point();
    boxes.push_back(0.4);
    s.replace(old, fresh, d.r.back(), d.c.back(), 0.4);
  }
  s.remove(d.ids[2]);
  s.remove(d.ids[5]);
  s.settle();
  expect_solved(d, s, boxes, true, o.tolerance);
  EXPECT_EQ(s.size(), 80 - 2);
  EXPECT_EQ(s.repair(), 0);  // f was kept exact: nothing to re-solve
}

TEST(DecompositionSvr, LoadStartsFromASolutionAndRejectsBadInput) {
  Data d;
  svr::DecompositionSvr s(d.store, {0.05, true}, {});
  std::vector<double> boxes;
  for (int k = 0; k < 30; ++k) boxes.push_back(1.0), d.add_point();
  svr::DecompositionSvr cold(d.store, {0.05, true}, {});
  for (size_t k = 0; k < 30; ++k) cold.add(d.ids[k], d.r[k], d.c[k], 1.0);
  cold.settle();
  const svr::Problem p = problem_of(d, cold, boxes, true);
  s.load(cold.ids(), p.target, p.bias_coef, p.box, cold.betas(), cold.bias());
  EXPECT_EQ(s.betas(), cold.betas());  // already within the tolerance: nothing moves
  EXPECT_THROW(s.add(d.ids[0], 0.0, 1.0, 1.0), std::logic_error);                      // a known id
  EXPECT_THROW(s.add(d.add_point(), std::nan(""), 1.0, 1.0), ConfigError);         // a NaN target
  EXPECT_THROW(s.add(d.add_point(), 0.0, 1.0, 0.0), ConfigError);                  // C = 0
  EXPECT_THROW(s.update_bound(987654, 1.0), std::out_of_range);                      // unknown id
  svr::DecompositionSettings bad;
  bad.tolerance = 0.0;
  EXPECT_THROW(svr::DecompositionSvr(d.store, {0.05, true}, bad), ConfigError);
}

TEST(SmoWarmStart, ReachesTheColdOptimumAndStaysAtIt) {
  Data d;
  for (int k = 0; k < 60; ++k) d.add_point();
  const DenseKernelMatrix k(gram(d.store, d.ids));
  svr::Problem p;
  p.target = Eigen::Map<const Vector>(d.r.data(), 60);
  p.bias_coef = Eigen::Map<const Vector>(d.c.data(), 60);
  p.box = Vector::Constant(60, 0.5);
  p.settings = {0.05, true};
  svr::SmoSettings tight;
  tight.tolerance = 1e-10;
  const svr::Solution cold = svr::solve_smo(k, p, tight);
  // A feasible start: β = 0.1 on sample 0 balanced by sample 1 (Σ c β = 0).
  svr::WarmStart start;
  start.beta = Vector::Zero(60);
  start.beta(0) = 0.1;
  start.beta(1) = -0.1 * p.bias_coef(0) / p.bias_coef(1);
  start.f = k.matrix() * start.beta;
  const svr::Solution warm = svr::solve_smo(k, p, tight, &start);
  EXPECT_NEAR(warm.info.objective, cold.info.objective, 1e-9);
  EXPECT_LT((k.matrix() * (warm.beta - cold.beta)).cwiseAbs().maxCoeff(), 1e-6);
  svr::WarmStart at_optimum{cold.beta, k.matrix() * cold.beta};
  EXPECT_EQ(svr::solve_smo(k, p, tight, &at_optimum).info.iterations, 0);
  start.beta(0) = 0.6;  // outside the box
  EXPECT_THROW(svr::solve_smo(k, p, tight, &start), std::logic_error);
}

}  // namespace
}  // namespace apibrm
