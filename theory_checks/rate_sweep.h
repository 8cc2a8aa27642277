// The n-sweep of Theorems 4.2 and 4.4 (`apibrm check rate`): for n = n_min, 2 n_min, .. ≤ n_max and
// `reps` independent data sets each, the Bellman residual ‖Q̂₁ − T^{π₀}Q̂₁‖_{2,ν} of the first policy
// evaluation (exact on finite domains, the unbiased generative-model estimate at held-out points
// from ν on continuous ones) and the loss ‖Q* − Q^{π_K}‖_{1,ρ} (exact Q* on finite domains, a grid
// Q* on continuous ones when a reference grid is given), with bootstrap log-log slopes. On the circle
// with the periodic kernel all are exact (circle_rate.h), with ‖Q̂₁ − Q^{π₀}‖_{2,ν} beside them, and
// the λ_n rule takes α = 1/b and ‖Q^{π₀}‖²_H from the truth unless given.
// requires: options valid (validate() names the flag); a base config of a domain with, on a
//           continuous domain, the reference grid for the loss; parse_grid_box: "lo:hi,lo:hi,..."
//           with state_dim pairs (ConfigError naming --reference-box otherwise).
// ensures:  reps rows per size, sizes doubling from n_min to n_max; residuals ≥ 0; the fits are
//           least-squares slopes of log mean against log n over n ≥ n0 with their bootstrap
//           intervals (slopes.h; NaN without bootstrap); the same sweep for the same seed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/config.h"
#include "theory_checks/grid_value_iteration.h"
#include "theory_checks/rate_analysis.h"

namespace apibrm::theory {

struct RateRow {
  long n = 0, rep = 0;
  double C = 0, epsilon = 0, residual = 0, residual_half = 0;  // half: the 95 % half-width of the squared norm (0 when exact)
  double loss = std::numeric_limits<double>::quiet_NaN();
  double q_error = std::numeric_limits<double>::quiet_NaN();  // ‖Q̂₁ − Q^{π₀}‖_{2,ν} where Q^{π₀} is exact
  double q_norm2 = 0;  // ‖Q̂₁ − b‖²_H
  Index support = 0;   // |S ∪ E| of the first policy evaluation
};

struct RateSweepOptions {
  long n_min = 100, n_max = 6400, reps = 10, bootstrap = 1000;
  long points = 2000, draws = 4;           // continuous: held-out points from ν, next-state draws each
  double n0 = 0;                            // the fits use n ≥ n0
  std::string c_rule = "fixed";             // "fixed" (svr.C) or "lambda" (Theorem 4.2's λ_n)
  std::string epsilon_rule = "fixed";       // "fixed" (svr.epsilon) or "sqrt" (ε_n = svr.epsilon·√(100/n) → 0)
  double alpha = std::numeric_limits<double>::quiet_NaN();    // capacity exponent of the λ_n rule
  double h_norm2 = std::numeric_limits<double>::quiet_NaN();  // ‖Q^{π₀}‖²_H (finite: computed when NaN)
  std::optional<GridSpec> reference;        // continuous: the reference grid's box and nodes
  long reference_draws = 10, loss_states = 100, loss_rollouts = 10;
  // 0: every run's seed is 1000 n + rep + 1; otherwise that number hashed with this stream (SplitMix64,
  // reduced to [1, 10⁹], the range of experiment.seed): check coverage's independent sweeps.
  std::uint64_t seed_stream = 0;
  // --resume: rows of an earlier sweep of the same config (its config_hash); a run (n, rep) whose
  // row is here with the same C is taken from it instead of made again (every run has its own
  // seeds, so the result is the one a sweep from scratch gives).
  std::vector<RateRow> resume_rows;
  std::string resume_config_hash;          // empty: no resume
  void validate() const;  // ConfigError names the flag (--n-min, ...)
};


// One measured quantity (a rate.csv column) raised to a power (1: the norm; 2: its square): the
// bootstrap slope of its per-n means, the weighted power-law fit with its lack-of-fit test, the
// size from which a power law fits, and the local slopes (rate_analysis.h).
struct RateAnalysis {
  std::string quantity;
  int power = 1;
  std::array<double, 3> fit{};
  PowerLawFit law;
  double from = std::numeric_limits<double>::quiet_NaN();
  std::vector<LocalSlope> local;
};

struct RateSweep {
  Config base;                      // the config the runs derive from (api.iterations = 1 when only Q̂₁ counts)
  std::string domain;
  int num_actions = 0;
  bool finite = false, reference = false;
  bool circle = false;              // the circle with the periodic kernel: every quantity exact (circle_rate.h)
  std::vector<RateRow> rows;
  std::vector<double> n;            // the sizes
  std::vector<std::vector<double>> residuals, losses, q_errors;  // per n, per repetition
  std::vector<double> support_mean;
  std::array<double, 3> residual_fit{}, loss_fit{}, q_error_fit{};  // {slope, 2.5 %, 97.5 %}
  // The residual (powers 1, 2), the loss where measured (1), q_error where exact (1, 2).
  std::vector<RateAnalysis> analyses;
  double alpha = std::numeric_limits<double>::quiet_NaN();  // the λ_n rule's (the circle's 1/b unless --alpha)
  bool exact() const { return finite || circle; }
  double h_norm2 = std::numeric_limits<double>::quiet_NaN();
  double reference_error = 0;       // mean |Q*_grid − Q*_coarse| over ρ
};

RateSweep rate_sweep(Config base, const RateSweepOptions& options);

// "lo:hi,lo:hi,...": a reference box over the state variables with `nodes` nodes each.
GridSpec parse_grid_box(const std::string& text, int state_dim, const std::string& domain, int nodes);

}  // namespace apibrm::theory
