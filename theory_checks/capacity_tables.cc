#include "theory_checks/capacity_tables.h"

namespace apibrm::theory {

namespace {
ColumnDoc kernel_doc() { return {"kernel", "", "base (the state-action kernel) or bellman (the Bellman kernel of eq. 3.40)"}; }
}  // namespace

const ColumnDoc& capacity_alpha_doc() {
  static const ColumnDoc d{"alpha", "", "the capacity exponent α = 1/b"};
  return d;
}

const Table<SpectrumRow>& capacity_spectrum_table() {
  using R = SpectrumRow;
  static const Table<R> t{"capacity_spectrum.csv",
                          "apibrm check capacity: the eigenvalues of each Gram matrix over n, in decreasing order.",
                          {bound<R>(kernel_doc(), [](const R& r) { return r.kernel; }),
                           {"i", "", "the eigenvalue's rank, 1-based", [](const R& r) { return Cell{static_cast<long>(r.i)}; }},
                           {"eigenvalue", "", "λ_i of K/n", [](const R& r) { return Cell{r.eigenvalue}; }}}};
  return t;
}

const Table<CapacityFitRow>& capacity_fit_table() {
  using R = CapacityFitRow;
  const auto fit = [](auto get) {
    return [get](const R& r) { return r.estimate ? Cell{get(*r.estimate)} : Cell{}; };
  };
  static const Table<R> t{
      "capacity_fit.csv",
      "apibrm check capacity: the fit λ_i ~ i^−b over the window, α = 1/b, with the half-sample interval on α (fit columns "
      "empty when no fit was possible).",
      {bound<R>(kernel_doc(), [](const R& r) { return r.kernel; }),
       {"size", "", "the Gram matrix's order", [](const R& r) { return Cell{static_cast<long>(r.size)}; }},
       {"b", "", "the fitted decay exponent", fit([](const CapacityEstimate& e) { return e.fit.b; })},
       {capacity_alpha_doc().name, capacity_alpha_doc().unit, capacity_alpha_doc().meaning,
        fit([](const CapacityEstimate& e) { return e.fit.alpha; })},
       {"alpha_ci_low", "", "the 95 % half-sample interval on α: lower end", fit([](const CapacityEstimate& e) { return e.alpha_low; })},
       {"alpha_ci_high", "", "its upper end", fit([](const CapacityEstimate& e) { return e.alpha_high; })},
       {"window_first", "", "the first eigenvalue rank of the fit window", fit([](const CapacityEstimate& e) { return static_cast<long>(e.fit.first); })},
       {"window_last", "", "the last", fit([](const CapacityEstimate& e) { return static_cast<long>(e.fit.last); })}}};
  return t;
}

}  // namespace apibrm::theory
