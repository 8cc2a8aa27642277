// The spectra behind Theorem 3.2 and eq. 3.39, on the operator D^π = I − γM^π over the 16
// chain-walk pairs, for π_0, π*, the uniform policy and 5 random deterministic policies.
#pragma once

#include "claims/ledger.h"

namespace apibrm::theory {

struct BellmanGramSpectra {
  double min_base = 0;     // λ_min(K)
  double min_bellman = 0;  // smallest λ_min(K̃), K̃ = D K Dᵀ (3.32)
  double max_gen = 0;      // largest generalised eigenvalue of (K̃, K)
  double max_dtd = 0;      // largest λ_max(DᵀD)
};

BellmanGramSpectra bellman_gram_spectra(const LedgerContext& c);

}  // namespace apibrm::theory
