#include "core/svr/info_columns.h"

namespace apibrm::svr {

namespace {
Cell count(Index n) { return Cell{static_cast<long>(n)}; }
}  // namespace

const InfoColumns& info_columns() {
  static const InfoColumns c{
      {"status", "", "the solver's status: converged, max_iter or numerical_failure", [](const Info& i) { return Cell{to_string(i.status)}; }},
      {"solver_iterations", "", "the solver's iterations (SMO pairs, working sets, path segments or Newton steps)",
       [](const Info& i) { return Cell{i.iterations}; }},
      {"objective", "", "the dual objective ½βᵀKβ + εΣ|β| − rᵀβ", [](const Info& i) { return Cell{i.objective}; }},
      {"dual_gap", "", "the dual solvers' max-violating-pair gap; the primal solvers' duality gap", [](const Info& i) { return Cell{i.dual_gap}; }},
      {"kkt_violation", "", "the largest violation of the KKT conditions (3.64) with the returned bias, over c_t",
       [](const Info& i) { return Cell{i.kkt_violation}; }},
      {"n_margin", "", "|S|: margin support vectors, 0 < |β_t| < C_t", [](const Info& i) { return count(i.n_margin); }},
      {"n_error", "", "|E|: error support vectors, |β_t| = C_t", [](const Info& i) { return count(i.n_error); }},
      {"n_remaining", "", "|R|: samples with β_t = 0", [](const Info& i) { return count(i.n_remaining); }},
      {"n_support", "", "|S ∪ E|: support vectors, β_t ≠ 0", [](const Info& i) { return count(i.n_support()); }},
  };
  return c;
}

}  // namespace apibrm::svr
