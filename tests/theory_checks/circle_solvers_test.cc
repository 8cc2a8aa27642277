// The rate study's solvers agree on the circle (docs/results/circle/README.md): on the same data
// (the rate sweep's, n ≤ 5000), the low-rank primal (api.solver = "low_rank": Q̂ on at most
// online.rank pivoted-Cholesky landmarks, the loss l_{ε,Δ} with Δ − ε = 10⁻⁴, the study's settings:
// rank 1000 for b = 2, 400 for b = 3, 4) gives the exact dual's Q̂₁ to a small fraction of
// ‖Q̂₁‖_{2,ν}, measured exactly in Fourier form. Printed per case (ctest -R circle_solvers --verbose)
// and asserted below 0.5 %. Measured with rank 1000: 1.3e-3 (b = 2, n = 1000: the rank's, unchanged
// by Δ), 2.0e-4 (b = 3, n = 2000) and 7.2e-4 (b = 4, n = 4000); with Δ − ε = 10⁻³ the last two are
// 2.0e-3 and 8.2e-3 (the loss's). With rank 400: 5.4e-4 (b = 3) and 7.3e-4 (b = 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "config/learner_options.h"
#include "config/setup.h"
#include "core/rl/api_brm.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "theory_checks/circle_rate.h"
#include "theory_checks/circle_truth.h"

namespace apibrm::theory {
namespace {

Config circle(int b, double q, const std::string& solver, int rank = 1000) {
  Config c = Config::defaults();
  for (const std::string s : {"domain.name=circle", "kernel.type=periodic", "svr.epsilon=0.01", "api.iterations=1",
                              "online.rank_tolerance=1e-10", "svr.delta=0.0101"})
    c.set(s);
  c.set("online.rank=" + std::to_string(rank));
  c.set("kernel.b=" + std::to_string(b));
  c.set("domain.reward_decay=" + std::to_string(q));
  c.set("api.solver=" + solver);
  return c;
}

// ‖Q̂_low_rank − Q̂_dual‖_{2,ν} / ‖Q̂_dual‖_{2,ν} on the rate sweep's data set (n, rep 0), at its λ_n C,
// for each rank.
std::vector<double> disagreement(int b, double q, long n, const std::vector<int>& ranks) {
  const Setup dual = make_setup(circle(b, q, "batch"));
  const CircleReference ref = *circle_reference(dual);
  const double lambda = std::pow(1.0 / (static_cast<double>(n) * ref.h_norm2), 1.0 / (1.0 + 2.0 * ref.alpha));
  const std::string C = "svr.C=" + std::to_string(1.0 / (2.0 * static_cast<double>(n) * lambda));
  Rng rng(static_cast<std::uint64_t>(1000 * n + 1));
  const Domain& domain = *dual.domain;
  Config cd = circle(b, q, "batch");
  const Dataset data = collect_transitions(domain, UniformPolicy(domain.num_actions()), n,
                                           static_cast<int>(cd.integer("sampling.steps")), rng, 1);
  cd.set(C);
  const ApiBrmResult rd = offline_api_brm(data, *dual.map, *dual.kernel, domain.discount(), api_options(cd, false));
  const CircleFunction fd = fourier_of(*rd.iterations.front().q, *dual.map, ref.frequencies);
  CircleFunction none;  // 0
  none.c.assign(static_cast<size_t>(domain.num_actions()), std::vector<Complex>(1, 0.0));
  std::vector<double> out;
  for (const int rank : ranks) {
    Config cl = circle(b, q, "low_rank", rank);
    cl.set(C);
    const Setup low = make_setup(cl);
    const ApiBrmResult rl = offline_api_brm(data, *low.map, *low.kernel, domain.discount(), api_options(cl, false));
    const CircleFunction fl = fourier_of(*rl.iterations.front().q, *low.map, ref.frequencies);
    out.push_back(std::sqrt(distance2(fl, fd, ref.truth->behaviour()) / distance2(fd, none, ref.truth->behaviour())));
    std::printf("circle b = %d, q = %g, n = %ld, rank %d: ||Q1_low_rank - Q1_dual|| / ||Q1_dual|| = %.3g\n", b, q, n, rank,
                out.back());
  }
  return out;
}

TEST(CircleSolvers, LowRankGivesTheDualsQ) {
  EXPECT_LT(disagreement(2, 2.0, 1000, {1000})[0], 0.005);
  for (const double rel : disagreement(3, 2.05, 2000, {1000, 400})) EXPECT_LT(rel, 0.005);
  for (const double rel : disagreement(4, 3.0, 4000, {1000, 400})) EXPECT_LT(rel, 0.005);
}

}  // namespace
}  // namespace apibrm::theory
