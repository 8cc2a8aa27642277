// What both SVR solvers return (docs/ARCHITECTURE.md, "The math contract"): β, b, the sets, Info.
// The KKT sets of thesis eq. (3.64): E error support vectors (|β_t| = C_t), S margin support
// vectors (0 < |β_t| < C_t), R remaining samples (β_t = 0).
//   requires: nothing (plain data).
//   ensures:  a solver's Solution has beta and sets of the problem's size, n_margin + n_error +
//             n_remaining = n, and dual_gap, kkt_violation ≥ 0; to_string names every Status.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace apibrm::svr {

enum class Status { converged, max_iter, numerical_failure };
std::string to_string(Status s);

enum class SvSet : std::uint8_t { remaining, margin, error };

// What each field means for each solver (their headers say more):
//   iterations    — SMO (smo.h): working-set pairs updated; decomposition (decomposition.h): working
//                   sets solved; incremental (incremental.h): path segments (set migrations) taken;
//                   primal Newton and low-rank (primal_newton.h, low_rank_primal.h): Newton steps.
//   dual_gap      — the dual solvers (SMO, decomposition, incremental): the max-violating-pair gap
//                   m(β) − M(β) in units of b, LIBSVM's stopping quantity (kkt.h PairGap; without a
//                   bias, the KKT violation); the primal solvers: the duality gap P + D_Δ ≥ 0 of the
//                   smoothed problem.
//   kkt_violation — the dual solvers: the largest violation of (3.64) with the returned b, divided
//                   by c_t; the primal solvers: their stationarity measure, in units of z.
struct Info {
  Status status = Status::converged;
  long iterations = 0;
  double objective = 0.0;       // ½βᵀKβ + εΣ|β| − rᵀβ
  double dual_gap = 0.0;        // see above: the pair gap (dual solvers) or the duality gap (primal solvers)
  double kkt_violation = 0.0;   // see above
  double solve_seconds = 0.0;
  Index n_margin = 0;           // |S|
  Index n_error = 0;            // |E|
  Index n_remaining = 0;        // |R|
  Index n_support() const { return n_margin + n_error; }
};

struct Solution {
  Vector beta;
  double bias = 0.0;
  std::vector<SvSet> sets;
  Info info;
};

}  // namespace apibrm::svr
