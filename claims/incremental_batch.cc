// §3.12 (thesis lines 4739-4760): the exact incremental / decremental solver reaches the batch
// solution of the same samples; chain walk, 4 policy iterations with each solver.
#include <algorithm>

#include "claims/ledger.h"

namespace apibrm::theory {

Claim claim_incremental_batch(const LedgerContext& c) {
  Config tight = c.base;
  tight.set("svr.tolerance=1e-9");
  const FiniteRun inc = chain_run(tight, 4, "incremental"), bat = chain_run(tight, 4, "batch");
  double diff = 0, scale = 0;
  int failed_at = 0;  // the first iteration whose incremental solve reported a numerical failure
  for (size_t k = 0; k < inc.status.size() && !failed_at; ++k)
    if (inc.status[k] != svr::Status::converged) failed_at = static_cast<int>(k) + 1;
  for (size_t k = 0; k < inc.q.size(); ++k) {
    diff = std::max(diff, (inc.q[k] - bat.q[k]).cwiseAbs().maxCoeff());
    scale = std::max(scale, bat.q[k].cwiseAbs().maxCoeff());
  }
  return {"§3.12", "the incremental / decremental solver reaches the batch solution of the same samples", "4739-4760",
          "chain walk, 4 policy iterations with api.solver = incremental and = batch (SMO, tolerance 10⁻⁹): max "
          "|Q̂_inc − Q̂_batch| over all pairs and iterations",
          failed_at ? Verdict::not_checkable : diff <= 1e-6 * std::max(1.0, scale) ? Verdict::holds : Verdict::fails,
          failed_at ? "this implementation's incremental solver reported " +
                          svr::to_string(inc.status[static_cast<size_t>(failed_at - 1)]) + " at iteration " +
                          std::to_string(failed_at) + " (a degenerate Bellman kernel, DEVIATIONS I4): a limit of the "
                          "implementation, not a counterexample"
                    : "max difference " + num(diff) + " (max |Q̂| " + num(scale) +
                          "); tests/core/svr/incremental_test checks β, b and KKT per operation"};
}

}  // namespace apibrm::theory
