// Sequential confirmation of a claim's threshold: a cell's confirmation seeds come in stated batches
// (looks at n₁ < n₂ < … < n_K seeds), and the verdict is taken at the first look whose interval of
// the mean excludes the threshold, or left undecided at the cap n_K. Looking K times at a level-α
// interval would err more often than α (three looks at 10, 20, 40 seeds of a normal metric: 0.117 at
// α = 0.05; Bonferroni 0.041, measured in sequential_confirmation_test), so every look uses a correction:
//   bonferroni  Student t at level 1 − α/K at each look (a union bound over the K looks; valid where
//               the t interval is, i.e. near-normal means);
//   betting     the hedged-capital confidence sequence for a metric bounded in [lower, upper]
//               (Waudby-Smith & Ramdas 2023, JRSS-B 86:1-27, Thm 3 with the predictable plug-in
//               λ of their eq. 26, c = 1/2, θ = 1/2): valid at every seed at once with no
//               assumption beyond the bounds, so for bimodal seed outcomes as well (nine seeds in
//               ten near 0.75, one at 0: the t interval of 10 seeds errs in 0.35 of trials, the
//               sequence in 0.002 over three looks); its running intersection is reported;
//   none        the uncorrected level-α t interval at every look, kept to measure what the
//               correction buys (sequential_confirmation_test), never a verdict.
// The seeds enter in the order given (the betting bets are predictable: each uses the seeds before).
//   requires: looks strictly increasing, looks[0] ≥ 2; alpha in (0, 1); for betting lower < upper
//             and every value in [lower, upper].
//   ensures:  at most one decided look, the first; low ≤ mean ≤ high at every look; the looks made
//             are those up to the decision, the cap or the values' end, and no further value is read.
#pragma once

#include <string>
#include <vector>

namespace apibrm::theory {

enum class LookCorrection { bonferroni, betting, none };
LookCorrection parse_look_correction(const std::string& s);  // ConfigError naming --correction
std::string to_string(LookCorrection c);

struct SequentialPlan {
  std::vector<int> looks{10, 20, 40};  // cumulative seeds at each look
  double alpha = 0.05;
  LookCorrection correction = LookCorrection::bonferroni;
  double lower = 0.0, upper = 1.0;  // the metric's range (betting)
};

enum class Side { above, below, undecided };
std::string to_string(Side s);

struct Look {
  int look = 0, seeds = 0;  // 1-based look; the seeds it uses
  double mean = 0.0, low = 0.0, high = 0.0;
  Side decision = Side::undecided;  // the interval above or below the threshold
};

struct SequentialVerdict {
  std::vector<Look> looks;  // the looks made, the last the deciding one or the cap
  Side decision = Side::undecided;
  int decided_at = 0;       // the deciding look, 0 when undecided
  bool pending = false;     // undecided, and the next look needs more values than were given
  double cap_half_width = 0.0;  // undecided: the interval's half-width at the cap (the effect it could detect)
  double seeds_needed = 0.0;    // undecided: the seeds a Bonferroni-t decision would need at the observed mean and sd
};

// ConfigError unless the plan meets its requirements (looks strictly increasing from at least 2
// seeds, alpha in (0, 1), lower < upper for betting).
void require_plan(const SequentialPlan& plan);

// The interval of the mean of values[0, n) at look k (1-based) of the plan.
Look look_at(const SequentialPlan& plan, const std::vector<double>& values, int k, double threshold);

// The looks in turn over `values` (in seed order) until one decides, the cap is reached, or the next
// look needs more values than there are (pending: a sweep runs the next batch and asks again); the
// values past the deciding look are not read.
SequentialVerdict confirm_sequentially(const SequentialPlan& plan, const std::vector<double>& values, double threshold);

// The hedged-capital confidence sequence of x in [0, 1] after each of its values (running
// intersection): [low, high] per prefix, on a grid of `grid` candidate means.
std::vector<std::pair<double, double>> betting_sequence(const std::vector<double>& x, double alpha, int grid = 2000);

}  // namespace apibrm::theory
