#include "theory_checks/coverage_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "core/text.h"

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
        [](const R& r) { return Cell{r.draw.kind}; }}},
      NumberText::exact};
  return t;
}

namespace {

double number_cell(const std::string& text, const std::string& where) {
  if (text.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw InputError(where + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

std::vector<CoverageReplication> read_replications(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  std::string line;
  std::string header = replications_table().header();
  header.pop_back();
  if (!std::getline(in, line) || line != header)
    throw InputError(path + ":1: not a replications.csv of this version (its header must be " + header + ")");
  std::vector<CoverageReplication> out;
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> c = split_csv_line(line);
    if (c.size() != replications_table().columns().size()) throw InputError(where + ": " + std::to_string(c.size()) + " cells, the header has " +
                                                                          std::to_string(replications_table().columns().size()));
    CoverageReplication r;
    r.row.estimator = c[0];
    r.row.case_name = c[1];
    r.row.parameter = c[2];
    r.row.n = static_cast<long>(number_cell(c[3], where));
    r.replication = static_cast<long>(number_cell(c[4], where));
    r.row.truth = number_cell(c[5], where);
    r.draw = IntervalDraw(number_cell(c[6], where), number_cell(c[7], where), number_cell(c[8], where), number_cell(c[10], where),
                          number_cell(c[11], where), c[12]);
    r.covered = c[9] == "1";
    if (std::isnan(r.row.truth) || r.replication < 0 || r.row.n < 1) throw InputError(where + ": a row without its truth, replication or n");
    out.push_back(std::move(r));
  }
  if (out.empty()) throw InputError(path + ": no replication rows");
  return out;
}

}  // namespace apibrm::theory
