// The settings of the two SVR solvers, in ProxSuite's shape (Settings / Results / Info; our results
// are svr::Solution of solution.h, the same for both solvers):
//   ProblemSettings     — what defines the optimisation problem (3.52) besides the samples, shared
//                         by both solvers: the tube width ε and whether there is a bias term b;
//   SmoSettings         — how the batch solver (smo.h) solves it: tolerance, shrinking, row cache, limit;
//   IncrementalSettings — how the exact incremental solver (incremental.h) keeps it solved;
//   DecompositionSettings — how the tolerance solver (decomposition.h) re-solves it;
//   PrimalSettings      — the primal finite-Newton solver (primal_newton.h): its loss ℓ_{ε,Δ}'s Δ
//                         (a different problem from (3.52) for finite Δ − ε) and its stopping rule;
//   LowRankSettings     — the low-rank solver (low_rank_svr.h): its landmark rule (the most
//                         landmarks m and the pivot tolerance) and the primal's Δ and stopping rule.
// The per-sample data (r_t, c_t, C_t) is in svr::Problem for the batch solver and in each add()
// for the incremental one. Every default here is the only place that default is written: the
// config schema reads it (config/option_fields.cc).
//   requires: nothing at construction (the defaults are valid).
//   ensures:  each validate() returns only when every field is in range, else a ConfigError naming
//             the config key (svr.*, online.*, api.*) of the first bad field.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace apibrm::svr {

struct ProblemSettings {
  double epsilon = 0.01;  // ε of the ε-insensitive loss (the thesis' chain-walk value, §5.5)
  bool use_bias = true;   // a bias term b (the equality constraint Σ c_t β_t = 0)
  void validate() const;  // ConfigError naming svr.epsilon
};

struct SmoSettings {
  double tolerance = 1e-3;                 // LIBSVM's -e: stop when the max-violating-pair gap is below
  bool shrinking = true;                   // LIBSVM's -h
  std::size_t cache_bytes = 100u << 20;    // LIBSVM's -m (100 MB) of kernel rows
  bool float_rows = false;                 // cache computed rows in float (LIBSVM's Qfloat; `apibrm svr`);
                                           // stored matrices and the Bellman kernels keep double rows
  long max_iterations = 0;                 // 0: max(10^7, 100·2n), as LIBSVM
  long polish_after = 100000;              // the first active-set polish (smo.h) after this many pair steps; 0: never
  long polish_every = 1000;                // and then one every this many
  void validate() const;
};

struct IncrementalSettings {
  long refactor_every = 200;               // check R against B every this many changes of S
  double kkt_tolerance = 1e-8;             // repair() re-adds samples violating KKT by more (scaled by c_t)
  std::size_t cache_bytes = 100u << 20;    // LRU cache of kernel columns of samples outside S
  long max_path_steps = 0;                 // path segments per operation before status max_iter (0: 100000 + 20 n)
  void validate() const;
};

struct DecompositionSettings {
  double tolerance = 1e-3;                 // stop when the max-violating-pair gap is below (LIBSVM's -e)
  long max_working = 1000;                 // the largest working set solved at once (a dense block)
  long max_rounds = 10000;                 // working sets per solve before giving up (status max_iter)
  void validate() const;
};

struct PrimalSettings {
  // Δ of ℓ_{ε,Δ} (Appendix 3B), > ε, may be +∞ (the quadratic-insensitive loss). Unset: ε + 10⁻³.
  std::optional<double> delta;
  double tolerance = 1e-9;        // stop when the stationarity of the primal, in units of z, is below
  long max_iterations = 500;      // Newton steps per solve, over all continuation stages
  bool continuation = true;       // from a cold start, solve at Δ − ε = 0.1·max|r|, 10× smaller, … first
  std::size_t cache_bytes = 100u << 20;  // kernel rows of the support samples (KernelRowCache)
  double delta_for(double epsilon) const { return delta ? *delta : epsilon + 1e-3; }
  void validate(double epsilon) const;   // ConfigError naming svr.delta or svr.tolerance
};

// How the low-rank solver's landmarks follow the data once there are `rank` of them (online.landmarks):
// arrival: they stay (the first m points of enough residual, a basis of the earliest data);
// reselect: chosen again by pivoted Cholesky over all the samples' points each time the arrivals
// since the last choice have doubled.
enum class LandmarkRule { arrival, reselect };
LandmarkRule parse_landmark_rule(const std::string& name);  // ConfigError naming online.landmarks
std::string to_string(LandmarkRule r);

struct LowRankSettings {
  long rank = 1000;                // m: the most landmarks (online.rank)
  // A candidate point z becomes a landmark while its pivoted-Cholesky residual
  // κ(z, z) − κ_L(z)ᵀ K_LL⁻¹ κ_L(z) (the squared distance of Φ(z) from the landmarks' span) exceeds
  // this (online.rank_tolerance).
  double pivot_tolerance = 1e-3;
  LandmarkRule landmarks = LandmarkRule::arrival;  // online.landmarks
  PrimalSettings primal = [] {     // Δ (svr.delta), the Newton steps' stopping rule
    PrimalSettings p;
    p.tolerance = 1e-8;            // in units of z: the largest change a full Newton step would make
    p.max_iterations = 200;        // Newton steps per policy period
    return p;
  }();
  void validate(double epsilon) const;  // ConfigError naming online.rank, online.rank_tolerance, svr.delta
};

}  // namespace apibrm::svr
