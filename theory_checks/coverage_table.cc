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

const Table<CoverageReplication>& replications_table() {
  using R = CoverageReplication;
  const CoverageColumns& c = coverage_columns();
  const auto row = [](const R& r) -> const CoverageRow& { return r.row; };
  static const Table<R> t{
      "replications.csv",
      "apibrm check coverage --replications: one row per estimator, case, parameter, n and replication.",
      {via<R>(c.estimator, row), via<R>(c.case_name, row), via<R>(c.parameter, row), via<R>(c.n, row),
       {"replication", "", "the replication r (its stream is that of seed, case, n and r)", [](const R& r) { return Cell{r.replication}; }},
       via<R>(c.truth, row),
       {"estimate", "", "the replication's point estimate", [](const R& r) { return Cell{r.draw.estimate}; }},
       bound<R>(check_docs().ci_low, [](const R& r) { return r.draw.low; }), bound<R>(check_docs().ci_high, [](const R& r) { return r.draw.high; }),
       {"covered", "", "1 when the interval holds the truth, else 0", [](const R& r) { return Cell{static_cast<long>(r.covered)}; }},
       {"standard_error", "", "the interval's own standard error, when it is estimate ± t·se (empty: it has none)",
        [](const R& r) { return Cell{r.draw.standard_error}; }},
       {"widened_by", "", "what was added to each end beyond t·se (capacity: alpha_truncation when conservative)",
        [](const R& r) { return Cell{r.draw.widened_by}; }},
       {"interval_type", "", "the interval's kind as its check labels it (capacity: jackknife, conservative or spread; empty where unstated)",
        [](const R& r) { return Cell{r.draw.kind}; }}}};
  return t;
}

}  // namespace apibrm::theory
