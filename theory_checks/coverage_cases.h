// The ground-truth cases of `apibrm check coverage` (theory_checks/coverage.h), one file each:
//   mixing           coverage_mixing.cc: the calibration processes of mixing_calibration.h, exact β(a)
//   residual         coverage_residual.cc: the chain walk's exact ‖Q̂ − T^π Q̂‖ under ν
//   concentrability  coverage_concentrability.cc: exact c(m) on the chain walk
//   capacity         coverage_capacity.cc: kernels with known Mercer spectra
//   rate             coverage_rate.cc: a synthetic regression whose error decays as n^{−1} exactly, and
//                    check rate's sweep on the circle against a reference sweep's range slope
// requires: nothing.
// ensures:  every case's truth is exact (closed form or an exact computation), one per parameter, except the
//           circle rate case's (truth_at: a reference sweep, its Monte-Carlo error stated there);
//           replicate draws only from the stream it is given (truth_at: a computation of its own).
#pragma once

#include <vector>

#include "theory_checks/coverage.h"

namespace apibrm::theory {

// percentile: the percentile bootstrap in place of the check's interval (CoverageIntervals).
std::vector<CoverageCase> mixing_coverage_cases(bool percentile = false);
std::vector<CoverageCase> residual_coverage_cases();
std::vector<CoverageCase> concentrability_coverage_cases(bool percentile = false);
std::vector<CoverageCase> capacity_coverage_cases();
std::vector<CoverageCase> rate_coverage_cases(bool percentile = false);
// The circle's rate case with a reference of `reference_reps` repetitions per size (the tests' small one).
CoverageCase circle_rate_coverage_case(long reference_reps);

}  // namespace apibrm::theory
