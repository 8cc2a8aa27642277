// Eqs. 4.17 / 4.20 (thesis lines 6641 and 6707): Theorem 4.4's loss rate is printed with two
// exponents, n^{−1/(2(1+2α))} in the statement and n^{−1/(1+2α)} at the end of its proof (DEVIATIONS T8).
#include "claims/ledger.h"

namespace apibrm::theory {

Claim claim_eq_4_17_4_20(const LedgerContext& c) {
  return {"eqs. 4.17 / 4.20", "Theorem 4.4's loss rate", "6641 and 6707",
          "the two printed exponents, and what Theorem 4.3 (linear in ‖ε_k‖_{2,ν}) gives from Theorem 4.2 (4.11)", Verdict::fails,
          "(4.17) states n^{−1/(2(1+2α))}, its proof ends with (4.20) n^{−1/(1+2α)}: at α = 0.5 −0.25 against −0.5. (4.20) is "
          "what (4.11) and Theorem 4.3 give; (4.17) is the rate if (4.11) bounded the squared norm, as in [5]/[35]. The "
          "chain-walk slope above (" +
              num(c.rate_slope(), 3) + ") is near the squared reading by the range's accident (DEVIATIONS T8), so no measurement "
              "here prefers either",
          {},
          {},
          {},
          {{"one sample", Verdict::not_run,
            "the circle study records the first evaluation only (api.iterations = 1): Theorem 4.4's loss of π_K needs K > 1"},
           {"expectation", Verdict::not_run, "the exact expectation serves the state-independent π₀ only (K = 1)"}}};
}

}  // namespace apibrm::theory
