// Theorem 3.2 (thesis lines 3556-3570): a non-degenerate base kernel gives a non-degenerate Bellman
// kernel K̃ = D K Dᵀ for any fixed policy.
#include "claims/bellman_gram_spectra.h"

namespace apibrm::theory {

Claim claim_thm_3_2(const LedgerContext& c) {
  const BellmanGramSpectra s = bellman_gram_spectra(c);
  return {"Thm 3.2", "a non-degenerate base kernel gives a non-degenerate Bellman kernel for any fixed policy", "3556-3570",
          "exact Bellman Gram matrix K̃ = D K Dᵀ over all 16 chain-walk pairs, D = I − γM^π, for π_0, π*, the uniform "
          "policy and 5 random deterministic policies",
          s.min_base > 0 && s.min_bellman > 0 ? Verdict::holds : Verdict::fails,
          "λ_min(K) = " + num(s.min_base) + ", smallest λ_min(K̃) = " + num(s.min_bellman)};
}

}  // namespace apibrm::theory
