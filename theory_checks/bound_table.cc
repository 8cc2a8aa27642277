#include "theory_checks/bound_table.h"

namespace apibrm::theory {

namespace {
using R = BoundRow;

// The columns of one form of the bound (fms or thesis): its right-hand side, r, C(π) and the residual part.
std::vector<Column<R>> form_columns(const std::string& form, const std::string& who, BoundSide BoundCheck::*side) {
  const auto of = [side](const R& r) -> const BoundSide& { return r.check.*side; };
  return {{"rhs_" + form, "", "the bound's right-hand side (" + who + ")", [of](const R& r) { return Cell{of(r).rhs}; }},
          {"r_" + form, "", "the r ∈ [0, 1] minimising it (" + who + ")", [of](const R& r) { return Cell{of(r).r}; }},
          {"c_pi_" + form, "", "its concentrability coefficient C_PI at that r (" + who +
           "; the sup over deterministic policies on a finite domain, the run's own policies on the circle)", [of](const R& r) { return Cell{of(r).concentrability}; }},
          {"residual_part_" + form, "", "its residual term: rhs minus the horizon part (" + who + ")",
           [of](const R& r) { return Cell{of(r).rhs - r.lead * of(r).horizon_term}; }}};
}

std::vector<Column<R>> holds_columns() {
  return {{"horizon_part", "", "2γ/(1 − γ)² γ^{K−1} R_max, the part that does not depend on the data",
           [](const R& r) { return Cell{r.lead * r.check.fms.horizon_term}; }},
          bound<R>(bound_docs().holds_fms, [](const R& r) { return r.check.loss <= r.check.fms.rhs ? 1L : 0L; }),
          bound<R>(bound_docs().holds_thesis, [](const R& r) { return r.check.loss <= r.check.thesis.rhs ? 1L : 0L; })};
}
}  // namespace

const BoundDocs& bound_docs() {
  static const BoundDocs d{{"holds_fms", "", "1 when loss ≤ rhs_fms, else 0 (the manifest: for every K)"},
                           {"holds_thesis", "", "1 when loss ≤ rhs_thesis, else 0 (the manifest: for every K)"}};
  return d;
}

const Table<BoundRow>& bound_table() {
  static const Table<R> t{
      "bound.csv",
      "apibrm check bound: Theorem 4.3 for K = 1..max-k, every quantity exact, on a finite domain or on the circle's grid "
      "(fms: Farahmand, Munos and Szepesvári 2010's form; thesis: eq. 4.15's printed form).",
      concat_columns<R>({{{"K", "", "the policy iterations K", [](const R& r) { return Cell{static_cast<long>(r.check.K)}; }},
                          {"loss", "", "‖Q* − Q^{π_K}‖_{1,ρ}, ρ uniform over state-action pairs (the circle: its initial law × uniform actions)", [](const R& r) { return Cell{r.check.loss}; }},
                          {"residual_l2_last", "", "‖ε_{K−1}‖_{2,ν}, the last evaluation's Bellman residual",
                           [](const R& r) { return Cell{r.check.residual_l2.back()}; }}},
                         form_columns("fms", "FMS 2010", &BoundCheck::fms),
                         form_columns("thesis", "thesis", &BoundCheck::thesis),
                         holds_columns()})};
  return t;
}

}  // namespace apibrm::theory
