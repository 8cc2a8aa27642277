// Processes with a known β-mixing sequence, for calibrating the estimators of mixing.h: three finite
// chains (exact β by eq. (A.1) of mixing.h) and two stationary Gaussian AR(1) processes.
// requires: lags ≥ 1; n ≥ 1.
// ensures:  exact_beta has `lags` entries in [0, 1]; simulate_path is stationary from its first
//           step (drawn from the stationary law), n × 1.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace apibrm::theory {

struct CalibrationProcess {
  std::string name;
  Matrix P;          // a finite chain's transition matrix; empty for AR(1)
  double phi = 0.0;  // the AR(1) coefficient when P is empty
};

// The 2-state chain, 3-state chain, 5-state lazy ring, AR(1) with φ = 0.5 and φ = 0.8.
std::vector<CalibrationProcess> calibration_processes();
// The exact β(a), a = 1..lags.
Vector exact_beta(const CalibrationProcess& p, int lags);
// A stationary path of n steps (one column), started from the stationary law.
Matrix simulate_path(const CalibrationProcess& p, long n, Rng& rng);

}  // namespace apibrm::theory
