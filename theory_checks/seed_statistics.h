// Reporting over seeds as Agarwal et al. (2021, "Deep Reinforcement Learning at the Edge of the
// Statistical Precipice", NeurIPS) and their `rliable` library do, for one task (a set-up) at a time:
//   probability of improvement  P(X > Y) = (1/(NM)) Σ_i Σ_j S(x_i, y_j), S = 1 if x > y, ½ if
//                               equal, 0 otherwise (the Mann-Whitney statistic over the N seeds of
//                               X and the M of Y), with a stratified bootstrap interval: the seeds
//                               of X and of Y resampled separately, percentile ends;
//   interquartile mean (IQM)    rliable's: scipy.stats.trim_mean(v, 0.25), the mean of the sorted
//                               values without the ⌊n/4⌋ lowest and ⌊n/4⌋ highest, with the same
//                               bootstrap;
//   success                     for bimodal seed outcomes (a seed reaches the reference's level or
//                               fails outright): the k of n seeds at or above a success level with
//                               its exact Clopper-Pearson 95 % interval, and the mean of those k.
// The bootstrap draws from Rng(seed), so the same inputs give the same interval.
//   requires: x, y non-empty and finite; reps ≥ 100; level in (0, 1).
//   ensures:  0 ≤ P ≤ 1 and low ≤ P ≤ high within [0, 1]; P(X > Y) + P(Y > X) = 1; min ≤ IQM ≤ max;
//             success: 0 ≤ k ≤ n, success_mean NaN when k = 0.
#pragma once

#include <cstdint>
#include <vector>

namespace apibrm::theory {

struct BootstrapEstimate {
  double value = 0.0, low = 0.0, high = 0.0;
};

double probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y);
BootstrapEstimate probability_of_improvement_interval(const std::vector<double>& x, const std::vector<double>& y, int reps = 2000,
                                                      std::uint64_t seed = 1, double level = 0.95);

double interquartile_mean(std::vector<double> v);
BootstrapEstimate interquartile_mean_interval(const std::vector<double>& v, int reps = 2000, std::uint64_t seed = 1, double level = 0.95);

struct SuccessSummary {
  int successes = 0, seeds = 0;
  double low = 0.0, high = 0.0;  // Clopper-Pearson 95 % interval of the success fraction
  double success_mean = 0.0;     // the mean over the successful seeds
};
SuccessSummary success_summary(const std::vector<double>& v, double success_level);

}  // namespace apibrm::theory
