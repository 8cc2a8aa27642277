#include "claims/bellman_gram_spectra.h"

#include <algorithm>
#include <random>

#include <Eigen/Eigenvalues>

#include "theory_checks/concentrability.h"
#include "theory_checks/interpolant.h"

namespace apibrm::theory {

namespace {
std::vector<TabularPolicy> policies(const LedgerContext& c) {
  const Index ns = c.run.mdp.num_states();
  const int na = c.run.mdp.num_actions();
  std::vector<TabularPolicy> out = {c.run.pi.front(), TabularMdp::to_stochastic(TabularMdp::greedy(c.q_star), na),
                                    Matrix::Constant(ns, na, 1.0 / na)};
  Rng prng(5);
  std::uniform_int_distribution<int> act(0, na - 1);
  for (int i = 0; i < 5; ++i) {
    DeterministicPolicy d(static_cast<size_t>(ns));
    for (auto& x : d) x = act(prng);
    out.push_back(TabularMdp::to_stochastic(d, na));
  }
  return out;
}
}  // namespace

BellmanGramSpectra bellman_gram_spectra(const LedgerContext& c) {
  const TabularMdp& mdp = c.run.mdp;
  const Index np = mdp.num_states() * mdp.num_actions();
  const Matrix Kb = pair_gram(c.run.setup, mdp.num_states(), mdp.num_actions());
  Eigen::SelfAdjointEigenSolver<Matrix> base_es(Kb);
  BellmanGramSpectra s;
  s.min_base = base_es.eigenvalues().minCoeff();
  s.min_bellman = 1e300;
  const Matrix k_inv_sqrt = base_es.operatorInverseSqrt();  // for the generalised eigenvalues of (K̃, K)
  for (const TabularPolicy& p : policies(c)) {
    const Matrix D = Matrix::Identity(np, np) - mdp.gamma() * state_action_kernel(mdp, p);
    const Matrix Kt = D * Kb * D.transpose();  // K̃_ij = ⟨Ψ^π_i, Ψ^π_j⟩ with Ψ^π = D^π Φ (3.32)
    s.min_bellman =
        std::min(s.min_bellman, Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (Kt + Kt.transpose())).eigenvalues().minCoeff());
    const Matrix G = k_inv_sqrt * Kt * k_inv_sqrt;
    s.max_gen = std::max(s.max_gen, Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (G + G.transpose())).eigenvalues().maxCoeff());
    s.max_dtd = std::max(s.max_dtd, Eigen::SelfAdjointEigenSolver<Matrix>(D.transpose() * D).eigenvalues().maxCoeff());
  }
  return s;
}

}  // namespace apibrm::theory
