// The grid search's confirmed cells (experiments/scripts/parameter_study.py, docs/RESULTS.md §7):
// for a Chapter 5 config, the cell each selection chose on the screening seeds and its results on
// the confirmation seeds, read from the recorded sweep tables RECORDED/sweeps/SETUP/
// (selection.csv, sweep.csv). The ledger's "tuned" columns judge each Chapter 5 claim there.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "theory_checks/sequential_confirmation.h"

namespace apibrm::theory {

struct TunedSetup {
  std::string setup;   // "pendulum", "pendulum_absorbing"
  std::string column;  // "tuned, defaults", "tuned, absorbing bias": the grid search and its reading
};

// The sweeps of a config: the defaults' grid and, where the study ran it, the absorbing bias form's.
std::vector<TunedSetup> tuned_setups(const std::string& config);

struct TunedCell {
  std::string cell;            // "kernel.sigma=1+svr.C=10+svr.epsilon=0.1"
  std::string metric;          // the metric the selection maximised ("survived_fraction")
  std::vector<double> values;  // the statistic on each finished confirmation run
  std::vector<long> seeds;     // their seeds
  // A sequential confirmation (apibrm sweep --confirm-looks; selection.csv): above, below, undecided,
  // pending or not judged; empty when the cell was confirmed on all its seeds at once.
  std::string decision;
  int decided_at = 0, look_n = 0;
  double look_low = 0.0, look_high = 0.0, cap_half_width = 0.0, seeds_needed = 0.0;
};

// The baselines of a set-up run on the confirmation seeds (apibrm compare, parameter_study.py):
// RECORDED/sweeps/SETUP/baselines.comparison.csv, the absorbing set-ups sharing the defaults' (a
// baseline does not depend on API-BRMε's bias form).
std::string tuned_baselines_file(const std::string& recorded, const std::string& setup);

// The cell chosen by the selection of the claim's metric alone (sparse = false) or under the
// sparsity constraint (sparse = true), with the statistic's confirmation values; an empty cell
// when no cell was eligible; none when the selection is not recorded.
std::optional<TunedCell> tuned_cell(const std::string& recorded, const std::string& setup, bool sparse, const std::string& statistic);

// The sequential plan the set-up's confirmation ran under (sweep.json's confirm_looks, error_rate,
// correction and metric_range); none when its cells were confirmed on all their seeds at once.
std::optional<SequentialPlan> tuned_plan(const std::string& recorded, const std::string& setup);

// "σ 1, C 10, ε 0.1" from a cell name.
std::string cell_text(const std::string& cell);

}  // namespace apibrm::theory
