// Concentrability on continuous domains by histogram density ratios (thesis
// Definition 4.2, eq. 4.14): for a distribution μ over state-action pairs and the sampling
// distribution ν, c = ‖dμ/dν‖_{2,ν} = (∫ (dμ/dν)² dν)^{1/2}. On a partition of the feature space
// φ(s) into cells A_j (a box of `bins` equal intervals per coordinate, the box spanned by the ν
// sample) times the actions,
//   ĉ² = Σ_j μ(A_j)² / ν(A_j),
// which is ≤ c² (Jensen on each cell), so ĉ underestimates and grows as the partition is refined;
// the check reports it for several `bins`. μ(A_j)² is estimated without bias, mass²·N_j(N_j − 1)/(N(N − 1)),
// ν(A_j) by its frequency; μ mass in cells without a ν sample (or outside the box) is reported
// apart: when it is > 0 the ratio dμ/dν is unbounded on the sample and c may be ∞.
// μ_m = ρ (P^π)^m is sampled by simulating trajectories of π from ρ (the domain's initial states,
// a₀ ~ π): the pairs (s_m, a_m) of the trajectories still running at step m. Terminated trajectories
// leave the sample, so μ_m is a sub-probability of total mass `mass` (docs/DEVIATIONS.md T5: the
// Q-error at an absorbing state is 0 and does not propagate).
//   requires: ν non-empty; μ and ν features of one dimension, actions in range; bins ≥ 1;
//             nu_block ≥ 1, replicates ≥ 0, level in (0, 1); m_max ≥ 0, trajectories ≥ 1.
//   ensures:  ĉ ≥ 0 (NaN for an empty μ), a lower bound of c in expectation; uncovered_mass in
//             [0, mass]; the interval's ends ≥ 0, {NaN, NaN} without replicates; the same numbers
//             for the same seed whatever the thread count; propagate_distribution has m_max + 1
//             samples of non-increasing mass.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/mdp/domain.h"
#include "core/rl/policy.h"

namespace apibrm::theory {

struct StateActionSample {
  Matrix features;               // φ(s) of each point, one row each
  std::vector<Action> actions;   // its action
  double mass = 1.0;             // total mass of the distribution the points are drawn from
};

struct HistogramConcentrability {
  int bins = 0;                  // per feature coordinate
  long cells = 0;                // cells (× actions) that hold a ν point
  double c = 0.0;                // ĉ over those cells
  double uncovered_mass = 0.0;   // μ mass in cells with no ν point
};

// The cells of a ν sample at one resolution: the box it spans and its count per cell. Built once
// and reused for every μ_m.
class CellHistogram {
 public:
  CellHistogram(const StateActionSample& nu, int bins);
  int bins() const { return bins_; }
  // The cell of a point; empty outside the box.
  std::string key(const Eigen::Ref<const Vector>& phi, Action a) const;
  const std::unordered_map<std::string, double>& counts() const { return counts_; }
  double total() const { return total_; }
  Index dim() const { return lo_.size(); }

 private:
  int bins_;
  Vector lo_, hi_;
  std::unordered_map<std::string, double> counts_;
  double total_ = 0;
};

HistogramConcentrability histogram_concentrability(const StateActionSample& mu, const CellHistogram& nu);
HistogramConcentrability histogram_concentrability(const StateActionSample& mu, const StateActionSample& nu, int bins);

// A bootstrap interval of ĉ at `level` (docs/DEVIATIONS.md T10): `replicates` times, the μ points are
// resampled independently (one per trajectory, and trajectories are independent) and the ν points in
// whole blocks of `nu_block` consecutive points (the episodes they were sampled in), and ĉ* is
// recomputed on the cells of `nu` with the resampled counts. The interval is the basic one,
// [ĉ − (q_hi − c_w), ĉ − (q_lo − c_w)], with q the quantiles of ĉ* and c_w the c of the law the
// resamples are drawn from (μ̂(A_j) = mass N_j/N, ν̂(A_j) the frequency): the bootstrap's upward
// bias (of the squared frequencies and of 1/ν̂) is removed. Clipped at 0; {NaN, NaN} when
// replicates is 0. `percentile`: the quantiles [q_lo, q_hi] themselves (for comparison, `check coverage
// --intervals percentile`).
enum class ConcentrabilityInterval { basic, percentile };
std::array<double, 2> histogram_concentrability_interval(const StateActionSample& mu, const StateActionSample& nu, const CellHistogram& cells,
                                                         long nu_block, int replicates, std::uint64_t seed, double level = 0.95,
                                                         ConcentrabilityInterval kind = ConcentrabilityInterval::basic);

// ν as `check concentrability` samples it: n transitions of the uniform behaviour in episodes of
// `steps` (collect_transitions), as (φ(s), a).
StateActionSample uniform_transition_sample(const Domain& domain, long n, int steps, Rng& rng);

// μ_0..μ_{m_max} of `trajectories` runs of pi from the domain's initial states.
std::vector<StateActionSample> propagate_distribution(const Domain& domain, const Policy& pi, int m_max, long trajectories, Rng& rng);

}  // namespace apibrm::theory
