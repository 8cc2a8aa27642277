// Eq. 3.39 (thesis lines 3718-3721): κ̃ ≤ λ̂₁ κ with λ̂₁ ≤ 1 the largest eigenvalue of (D̂^π)ᵀD̂^π.
// Measured: the largest generalised eigenvalue of (K̃, K), the smallest λ̂₁ for which
// vᵀK̃v ≤ λ̂₁ vᵀKv (DEVIATIONS T6).
#include "claims/bellman_gram_spectra.h"

namespace apibrm::theory {

Claim claim_eq_3_39(const LedgerContext& c) {
  const BellmanGramSpectra s = bellman_gram_spectra(c);
  return {"eq. 3.39", "κ̃ ≤ λ̂₁ κ with λ̂₁ ≤ 1 the largest eigenvalue of (D̂^π)ᵀD̂^π", "3718-3721",
          "the same 8 policies: the largest generalised eigenvalue of (K̃, K) (the operator norm² of D^π on the span, the "
          "smallest λ̂₁ for which vᵀK̃v ≤ λ̂₁ vᵀKv) and λ_max(DᵀD)",
          s.max_gen <= 1 + 1e-12 ? Verdict::holds : Verdict::fails,
          "largest generalised eigenvalue " + num(s.max_gen) + ", largest λ_max(DᵀD) " + num(s.max_dtd) +
              ": λ̂₁ > 1 (D = I − γM is not a contraction in norm: M is stochastic, not orthogonal)"};
}

}  // namespace apibrm::theory
