#include "theory_checks/mixing_tables.h"

#include "theory_checks/check_columns.h"

namespace apibrm::theory {

namespace {
struct MixingDocs {
  ColumnDoc lag, beta_hat, ci_low, ci_high, estimator, n, beta_corrected;  // ci_low, ci_high, n: check_docs()
};
const MixingDocs& docs() {
  static const MixingDocs d{
      check_docs().lag,
      {"beta_hat", "", "β̂(a): the estimated β-mixing coefficient at lag a"},
      check_docs().ci_low,
      check_docs().ci_high,
      {"estimator", "", "plug_in (on the path's own values, a finite state space), extrapolated (real-valued states: the bin sweep "
                        "extrapolated to zero width, the default) or histogram (real-valued states at `bins` bins)"},
      check_docs().n,
      {"beta_corrected", "",
       "β̂(a) − (mean β̂*(a) − β_world(a)): the bootstrap's bias-corrected estimate, the point the basic and chain intervals are built "
       "around (empty without the bootstrap)"},
  };
  return d;
}
Cell at(const Vector& v, Index i) { return Cell{v(i)}; }
}  // namespace

const char* estimator_name(const MixingEstimate& e) { return e.finite ? "plug_in" : e.extrapolated ? "extrapolated" : "histogram"; }

const char* mixing_interval_kind(const MixingEstimate& e) { return e.finite && e.interval == MixingInterval::chain ? "confidence" : "spread"; }

std::string mixing_interval_note(const MixingEstimate& e) {
  if (e.finite && e.interval == MixingInterval::chain)
    return "confidence intervals: 0.915-0.965 coverage on three finite chains at n >= 10^4; a spread at a lag where a cell of P^a equals pi "
           "exactly (the plug-in's kink: the chain walk's lag 3 covers 0.875; DEVIATIONS T19)";
  if (e.finite) return "spreads, not confidence intervals: the block bootstrap misses the plug-in's bias (DEVIATIONS T9)";
  if (e.extrapolated)
    return "spreads, not confidence intervals: on AR(1) they hold the path's beta in 0.880-0.930 of paths at n = 10^4, on the circle's "
           "position 0.705-0.925 (the binned path is not the fitted chain, and the bias correction's own variance is left out; DEVIATIONS T22)";
  return "spreads for the binned path's beta, below the path's own (data processing): they miss it where the bins are coarse "
         "(AR(1) phi = 0.8, lag 1: 0.305 at n = 10^4; DEVIATIONS T9, T22)";
}

const Table<MixingLagRow>& mixing_lags_table() {
  using R = MixingLagRow;
  const MixingDocs& d = docs();
  const auto i = [](const R& r) { return static_cast<Index>(r.lag_index); };
  static const Table<R> t{"mixing.csv",
                          "apibrm check mixing: β̂ at each lag, with the interval of mixing_fit.csv's `interval` kind.",
                          {bound<R>(d.lag, [](const R& r) { return static_cast<long>(r.estimate.lags[r.lag_index]); }),
                           {d.beta_hat.name, d.beta_hat.unit, d.beta_hat.meaning, [i](const R& r) { return at(r.estimate.beta, i(r)); }},
                           {d.ci_low.name, d.ci_low.unit, d.ci_low.meaning, [i](const R& r) { return at(r.estimate.ci_low, i(r)); }},
                           {d.ci_high.name, d.ci_high.unit, d.ci_high.meaning, [i](const R& r) { return at(r.estimate.ci_high, i(r)); }},
                           {d.beta_corrected.name, d.beta_corrected.unit, d.beta_corrected.meaning,
                            [i](const R& r) { return at(r.estimate.beta_corrected, i(r)); }}}};
  return t;
}

const Table<MixingFitRow>& mixing_fit_table() {
  using R = MixingFitRow;
  const MixingDocs& d = docs();
  const auto fitted = [](const R& r) { return r.estimate.fit.lags_used > 0; };
  static const Table<R> t{
      "mixing_fit.csv",
      "apibrm check mixing: the descriptive fit β(a) ≈ β̄₀ exp(−β̄₁ a) of the bias-corrected β̃ over the lags whose interval excludes 0 "
      "(without a bootstrap: of β̂ over the lags above twice the noise floor) (one row; the "
      "manifest's results are these fields).",
      {{"beta0", "", "β̄₀ (empty when no lag is used)", [fitted](const R& r) { return fitted(r) ? Cell{r.estimate.fit.beta0} : Cell{}; }},
       {"beta1", "", "β̄₁, the exponential rate (empty when no lag is used)",
        [fitted](const R& r) { return fitted(r) ? Cell{r.estimate.fit.beta1} : Cell{}; }},
       {"beta1_ci_low", "", "the bootstrap interval of β̄₁ (basic; percentile with --interval percentile): lower end", [](const R& r) { return Cell{r.estimate.beta1_low}; }},
       {"beta1_ci_high", "", "its upper end", [](const R& r) { return Cell{r.estimate.beta1_high}; }},
       {"lags_used", "", "the lags fitted (0: the rate is not identifiable)",
        [](const R& r) { return Cell{static_cast<long>(r.estimate.fit.lags_used)}; }},
       {"noise_floor", "", "β̂ between blocks n/2 apart: the estimator's floor", [](const R& r) { return Cell{r.estimate.noise_floor}; }},
       bound<R>(d.estimator, [](const R& r) { return std::string(estimator_name(r.estimate)); }),
       bound<R>(check_docs().bins, [](const R& r) { return static_cast<long>(r.estimate.bins); }),
       {"memory", "", "the block length d of the blocks compared (--memory)", [](const R& r) { return Cell{static_cast<long>(r.memory)}; }},
       bound<R>(d.n, [](const R& r) { return static_cast<long>(r.n); }),
       {"interval", "", "the bootstrap interval used: percentile, basic or chain", [](const R& r) { return Cell{to_string(r.estimate.interval)}; }},
       {"interval_kind", "", "confidence (measured near nominal: the plug-in with the chain bootstrap) or spread (real-valued paths, the block "
                             "bootstraps: DEVIATIONS T9, T22)",
        [](const R& r) { return Cell{std::string(mixing_interval_kind(r.estimate))}; }},
       {"segments", "", "the episodes (segments) whose within-episode pairs were counted (1: one path)",
        [](const R& r) { return Cell{r.estimate.segments}; }},
       {"stationarity_p", "", "the p-value of the sign-flip test that the first and second halves of the pieces have one marginal "
                              "(theory_checks/stationarity.h; small: the path looks non-stationary)",
        [](const R& r) { return Cell{r.estimate.stationarity.p_value}; }},
       {"stationarity_pieces", "", "the test's pieces: the episodes when there are at least 20, else 20 cut from the path",
        [](const R& r) { return Cell{r.estimate.stationarity.pieces}; }},
       {"rate_test_p", "", "--test-rate B0,B,KAPPA: the p-value of H0 beta(a) <= B0 exp(-B a^KAPPA) at every lag (mixing_rate_test.h; empty "
                           "without the test)",
        [](const R& r) { return r.estimate.rate_test.run ? Cell{r.estimate.rate_test.p_value} : Cell{}; }},
       {"rate_test_lag", "", "the lag where the estimate is furthest above the null's bound, in standard deviations (empty without the test)",
        [](const R& r) { return r.estimate.rate_test.run ? Cell{static_cast<long>(r.estimate.rate_test.worst_lag)} : Cell{}; }},
       {"rate_test_upper", "", "the largest rate B the test does not reject with the given B0 and KAPPA: an upper confidence bound for the "
                               "rate (inf: none rejected; empty without the test)",
        [](const R& r) { return r.estimate.rate_test.run ? Cell{r.estimate.rate_test.rate_upper} : Cell{}; }}}};
  return t;
}

const Table<CalibrationRow>& calibration_table() {
  using R = CalibrationRow;
  const MixingDocs& d = docs();
  static const Table<R> t{
      "calibration.csv",
      "apibrm check mixing-calibration: one row per lag of every simulated path.",
      {{"process", "", "the simulated process (calibration_processes)", [](const R& r) { return Cell{r.process}; }},
       bound<R>(d.n, [](const R& r) { return r.n; }),
       bound<R>(d.lag, [](const R& r) { return static_cast<long>(r.lag_index + 1); }),
       bound<R>(check_docs().beta_exact, [](const R& r) { return at(r.exact, r.lag_index); }),
       {d.beta_hat.name, d.beta_hat.unit, d.beta_hat.meaning, [](const R& r) { return at(r.estimate.beta, r.lag_index); }},
       {d.ci_low.name, d.ci_low.unit, d.ci_low.meaning, [](const R& r) { return r.bootstrap ? at(r.estimate.ci_low, r.lag_index) : Cell{}; }},
       {d.ci_high.name, d.ci_high.unit, d.ci_high.meaning, [](const R& r) { return r.bootstrap ? at(r.estimate.ci_high, r.lag_index) : Cell{}; }},
       {d.beta_corrected.name, d.beta_corrected.unit, d.beta_corrected.meaning,
        [](const R& r) { return r.bootstrap ? at(r.estimate.beta_corrected, r.lag_index) : Cell{}; }},
       bound<R>(d.estimator, [](const R& r) { return std::string(estimator_name(r.estimate)); })}};
  return t;
}

}  // namespace apibrm::theory
