// `apibrm check mixing` and `check mixing-calibration` as tables, each described once
// (core/table.h): mixing.csv (β̂ per lag), mixing_fit.csv (the exponential fit; the manifest's
// results and Python's estimate_mixing dict take its cells) and calibration.csv.
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include <string>

#include "core/table.h"
#include "theory_checks/mixing.h"

namespace apibrm::theory {

// "plug_in" (on the path's own values), "extrapolated" or "histogram": the estimator e used.
const char* estimator_name(const MixingEstimate& e);
// "confidence" where the interval's measured coverage is near nominal (the plug-in with the chain
// bootstrap: 0.915-0.965 on three finite chains at n ≥ 10⁴, DEVIATIONS T9), else "spread" (real-valued
// paths, T22; the block bootstraps, T9), with the reason in one line (mixing_interval_note).
const char* mixing_interval_kind(const MixingEstimate& e);
std::string mixing_interval_note(const MixingEstimate& e);

struct MixingLagRow {
  const MixingEstimate& estimate;
  size_t lag_index = 0;
};
const Table<MixingLagRow>& mixing_lags_table();

struct MixingFitRow {
  const MixingEstimate& estimate;
  int memory = 1;  // MixingOptions::memory
  Index n = 0;     // the path's length
};
const Table<MixingFitRow>& mixing_fit_table();

struct CalibrationRow {
  const std::string& process;
  long n = 0;
  const MixingEstimate& estimate;
  const Vector& exact;  // β(a), a = 1..
  Index lag_index = 0;
  bool bootstrap = false;  // the interval columns are empty without it
};
const Table<CalibrationRow>& calibration_table();

}  // namespace apibrm::theory
