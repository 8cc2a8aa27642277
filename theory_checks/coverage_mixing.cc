// Coverage cases of `check mixing`: the processes of mixing_calibration.h (three finite chains, the
// plug-in estimator; two Gaussian AR(1), the histogram estimator), β(1..4) against the exact values,
// with the estimator's defaults (MixingOptions) except max_lag = 4.
#include <random>

#include "theory_checks/coverage_cases.h"
#include "theory_checks/mixing.h"
#include "theory_checks/mixing_calibration.h"

namespace apibrm::theory {

std::vector<CoverageCase> mixing_coverage_cases() {
  constexpr int kLags = 4;
  std::vector<CoverageCase> cases;
  for (const CalibrationProcess& p : calibration_processes()) {
    CoverageCase c;
    c.estimator = "mixing";
    c.name = p.name;
    c.size_meaning = "steps of the path";
    c.min_n = 1000;
    const Vector exact = exact_beta(p, kLags);
    for (int a = 1; a <= kLags; ++a) {
      c.parameters.push_back("beta(" + std::to_string(a) + ")");
      c.truth.push_back(exact(a - 1));
    }
    c.replicate = [p](long n, double level, Rng& rng) {
      const Matrix path = simulate_path(p, n, rng);
      MixingOptions o;
      o.max_lag = kLags;
      o.level = level;
      o.seed = rng();
      const MixingEstimate e = estimate_mixing(path, o);
      std::vector<IntervalDraw> d;
      for (int a = 0; a < kLags; ++a) d.push_back({e.beta(a), e.ci_low(a), e.ci_high(a)});
      return d;
    };
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace apibrm::theory
