// The chain-walk control problem (thesis §5.5, lines 8009-8064; Lagoudakis & Parr 2003 [48], §9.1).
//   States 1..N (the raw state is the state number), actions 0 = L, 1 = R.
//   The intended move succeeds w.p. 1 − noise (thesis: P_s = 0.9) and goes the opposite way
//   w.p. noise (P_f = 0.1); moves are clamped at the ends 1 and N.
//   The reward depends on the current state: r(s, a) = 1 if s is a reward state, else 0.
//   γ = 0.9. φ(s) is the one-hot vector of s (thesis Σ = I_9: 8 one-hot components + 1 action).
// Variants (docs/DEVIATIONS.md CW2):
//   thesis8 — N = 8, reward +1 at every interior state, 0 at the ends 1 and N (optimal RRRRLLLL);
//   lspi4   — N = 4, +1 at states 2, 3 (optimal RRLL);
//   lspi20  — N = 20, +1 at states 1 and 20;
//   lspi50  — N = 50, +1 at states 10 and 41.
// Parameters: chain_walk_spec() in the .cc (names, defaults, units, meanings).
// requires: those of Domain (core/mdp/domain.h): states of state_dim() entries, actions in
//           [0, num_actions()); Options within the ranges validate() states.
// ensures:  those of Domain; tabular() is the exact MDP of the same dynamics; from_params + validate() throw ConfigError naming domain.<parameter>
//           for an unknown parameter or a value out of range.
#pragma once

#include <vector>

#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

class ChainWalk final : public Domain {
 public:
  struct Options {
    int states = 8;
    std::vector<int> reward_states = {2, 3, 4, 5, 6, 7};
    double noise = 0.1;
    double gamma = 0.9;
    int initial_state = 0;  // 0: uniform
    std::string variant = "thesis8";

    static Options variant_defaults(const std::string& variant);
    static Options from_params(const DomainParams& p);
    void validate() const;
  };

  ChainWalk();
  explicit ChainWalk(Options options);

  std::string name() const override { return "chain_walk"; }
  int state_dim() const override { return 1; }
  int num_actions() const override { return 2; }
  double discount() const override { return options_.gamma; }
  std::vector<std::string> state_names() const override { return {"state"}; }
  std::vector<std::string> action_names() const override { return {"L", "R"}; }
  State initial_state(Rng& rng) const override;
  StepResult transition(const State& s, Action a, Rng& rng) const override;
  Vector features(const State& s) const override;
  int feature_dim() const override { return options_.states; }
  std::optional<TabularMdp> tabular() const override;
  State state_of_index(Index i) const override;
  Index tabular_index(const State& s) const override;

  const Options& options() const { return options_; }
  double reward(int state_number) const;

 private:
  Options options_;
};

}  // namespace apibrm
