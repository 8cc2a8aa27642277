#include "theory_checks/capacity_tables.h"

namespace apibrm::theory {

namespace {
ColumnDoc kernel_doc() { return {"kernel", "", "base (the state-action kernel) or bellman (the Bellman kernel of eq. 3.40)"}; }
}  // namespace

const ColumnDoc& capacity_alpha_doc() {
  static const ColumnDoc d{"alpha", "", "the capacity exponent α: the effective dimension's slope −d log N / d log λ, or 1/b of the window fit"};
  return d;
}

const Table<SpectrumRow>& capacity_spectrum_table() {
  using R = SpectrumRow;
  static const Table<R> t{"capacity_spectrum.csv",
                          "apibrm check capacity: the eigenvalues of each Gram matrix over n, in decreasing order (the effective dimension: "
                          "those of its pivoted Cholesky factor, lower bounds within the residual trace).",
                          {bound<R>(kernel_doc(), [](const R& r) { return r.kernel; }),
                           {"i", "", "the eigenvalue's rank, 1-based", [](const R& r) { return Cell{static_cast<long>(r.i)}; }},
                           {"eigenvalue", "", "λ_i of K/n", [](const R& r) { return Cell{r.eigenvalue}; }}}};
  return t;
}

const Table<DimensionRow>& capacity_dimension_table() {
  using R = DimensionRow;
  static const Table<R> t{
      "capacity_dimension.csv",
      "apibrm check capacity --method effective-dimension: N(λ) = Σ μ_i/(μ_i + λ) at the 9 points of each fit's range, for all n "
      "points and the nested sub-samples of n/16 and n/4.",
      {bound<R>(kernel_doc(), [](const R& r) { return r.kernel; }),
       {"sample_points", "", "the sample the fit uses (n, n/4 or n/16)", [](const R& r) { return Cell{static_cast<long>(r.fit.points)}; }},
       {"dimension_lambda", "", "λ, from log(points)/points to 10 times that", [](const R& r) { return Cell{r.fit.lambdas[r.j]}; }},
       {"effective_dimension", "", "N(λ) of the factor (a lower bound)", [](const R& r) { return Cell{r.fit.dims[r.j]}; }},
       {"effective_dimension_upper", "", "N(λ) + residual trace / λ (an upper bound)", [](const R& r) { return Cell{r.fit.dims_upper[r.j]}; }}}};
  return t;
}

const Table<CapacityFitRow>& capacity_fit_table() {
  using R = CapacityFitRow;
  const auto win = [](auto get) { return [get](const R& r) { return r.window ? Cell{get(*r.window)} : Cell{}; }; };
  const auto dim = [](auto get) { return [get](const R& r) { return r.dimension ? Cell{get(*r.dimension)} : Cell{}; }; };
  const auto either = [](auto w, auto d) {
    return [w, d](const R& r) { return r.window ? Cell{w(*r.window)} : r.dimension ? Cell{d(*r.dimension)} : Cell{}; };
  };
  using W = CapacityEstimate;
  using D = DimensionEstimate;
  static const Table<R> t{
      "capacity_fit.csv",
      "apibrm check capacity: α with its interval under the method used (the other method's columns empty; all fit columns empty "
      "when no fit was possible).",
      {bound<R>(kernel_doc(), [](const R& r) { return r.kernel; }),
       {"size", "", "the Gram matrix's order", [](const R& r) { return Cell{static_cast<long>(r.size)}; }},
       {"fit_method", "", "effective-dimension or window", [](const R& r) {
          return r.window ? Cell{std::string("window")} : r.dimension ? Cell{std::string("effective-dimension")} : Cell{};
        }},
       {capacity_alpha_doc().name, capacity_alpha_doc().unit, capacity_alpha_doc().meaning,
        either([](const W& e) { return e.fit.alpha; }, [](const D& e) { return e.fit.alpha; })},
       {"alpha_ci_low", "", "the 95 % interval on α: lower end (window: the half-sample spread)",
        either([](const W& e) { return e.alpha_low; }, [](const D& e) { return e.fit.alpha_low; })},
       {"alpha_ci_high", "", "its upper end", either([](const W& e) { return e.alpha_high; }, [](const D& e) { return e.fit.alpha_high; })},
       {"alpha_interval", "",
        "jackknife (the effective dimension's block jackknife; measured coverage 0.895-0.99 at n = 10^4, T21: not yet a confidence "
        "interval), conservative (that widened by alpha_truncation: the factor stopped at --max-rank) or spread (the window's, T13)",
        either([](const W&) { return std::string("spread"); }, [](const D& e) { return std::string(e.fit.conservative ? "conservative" : "jackknife"); })},
       {"capacity_verdict", "", "the effective dimension's exponent over n/16, n/4, n: super-polynomial, power law, undecided, not judged",
        dim([](const D& e) { return e.verdict; })},
       {"alpha_sixteenth", "", "α on the nested sub-sample of n/16 points", dim([](const D& e) { return e.nested.empty() ? std::nan("") : e.nested[0].alpha; })},
       {"alpha_quarter", "", "α on the nested sub-sample of n/4 points", dim([](const D& e) { return e.nested.empty() ? std::nan("") : e.nested[1].alpha; })},
       {"lambda_low", "", "the range's lower end log(n)/n", dim([](const D& e) { return e.fit.lambda_low; })},
       {"lambda_high", "", "its upper end, 10 log(n)/n", dim([](const D& e) { return e.fit.lambda_high; })},
       {"factor_rank", "", "pivots of the partial (pivoted Cholesky) factorisation", dim([](const D& e) { return static_cast<long>(e.rank); })},
       {"residual_trace", "", "the trace of K/n the factor leaves out", dim([](const D& e) { return e.residual_trace; })},
       {"alpha_truncation", "", "the bound on how far the factor's left-out trace can move α (Σ_j |w_j| log(N_upper/N) at the range's points)", dim([](const D& e) { return e.fit.alpha_truncation; })},
       {"alpha_uncorrected", "", "α before the half-sample bias correction", dim([](const D& e) { return e.fit.alpha_uncorrected; })},
       {"b", "", "the window fit's decay exponent", win([](const W& e) { return e.fit.b; })},
       {"window_first", "", "the first eigenvalue rank of the fit window", win([](const W& e) { return static_cast<long>(e.fit.first); })},
       {"window_last", "", "the last", win([](const W& e) { return static_cast<long>(e.fit.last); })}}};
  return t;
}

}  // namespace apibrm::theory
