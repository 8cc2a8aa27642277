#include "theory_checks/coverage_table.h"

#include "theory_checks/check_columns.h"

namespace apibrm::theory {

const CoverageColumns& coverage_columns() {
  using R = CoverageRow;
  static const CoverageColumns c{
      {"estimator", "", "the estimator checked (mixing, residual, concentrability, capacity or rate)", [](const R& r) { return Cell{r.estimator}; }},
      {"case", "", "the ground-truth case", [](const R& r) { return Cell{r.case_name}; }},
      {"parameter", "", "the quantity its interval estimates", [](const R& r) { return Cell{r.parameter}; }},
      bound<R>(check_docs().n, [](const R& r) { return r.n; }),
      {"nominal", "", "the interval's nominal level", [](const R& r) { return Cell{r.nominal}; }},
      {"reps", "", "the replications", [](const R& r) { return Cell{r.reps}; }},
      {"truth", "", "the parameter's exact value", [](const R& r) { return Cell{r.truth}; }},
      {"coverage", "", "the fraction of replications whose interval holds the truth", [](const R& r) { return Cell{r.coverage}; }},
      {"wilson_low", "", "the coverage's Wilson 95 % interval: lower end", [](const R& r) { return Cell{r.wilson_low}; }},
      {"wilson_high", "", "its upper end", [](const R& r) { return Cell{r.wilson_high}; }},
      {"mean_width", "", "the mean interval width (over the replications with an interval)", [](const R& r) { return Cell{r.mean_width}; }},
      {"mean_bias", "", "the mean of estimate − truth", [](const R& r) { return Cell{r.mean_bias}; }},
      {"failed", "", "replications without an interval (the estimator refused the sample)", [](const R& r) { return Cell{r.failed}; }},
  };
  return c;
}

const Table<CoverageRow>& coverage_table() {
  const CoverageColumns& c = coverage_columns();
  static const Table<CoverageRow> t{"coverage.csv",
                                    "apibrm check coverage: one row per estimator, case, parameter and n.",
                                    {c.estimator, c.case_name, c.parameter, c.n, c.nominal, c.reps, c.truth, c.coverage, c.wilson_low,
                                     c.wilson_high, c.mean_width, c.mean_bias, c.failed}};
  return t;
}

}  // namespace apibrm::theory
