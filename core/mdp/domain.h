// The generative-model interface every benchmark implements (thesis §5.4: "the simulation is
// implemented using a generative model"). A domain samples initial states and next states; finite
// domains also expose their exact model as a TabularMdp for exact policy evaluation.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mdp/tabular_mdp.h"
#include "core/types.h"

namespace apibrm {

struct StepResult {
  double reward = 0.0;
  State next_state;
  bool terminal = false;
  bool goal = false;  // the transition reached the task's goal (car at the top, bicycle at the goal)
};

class Domain {
 public:
  virtual ~Domain() = default;

  virtual std::string name() const = 0;
  virtual int state_dim() const = 0;
  virtual int num_actions() const = 0;
  virtual double discount() const = 0;
  // Seconds of simulated time per step (continuous domains); 1 for finite ones.
  virtual double control_step() const { return 1.0; }
  // Names of the raw state variables, in order (CSV headers).
  virtual std::vector<std::string> state_names() const = 0;
  // Short names of the actions, in index order ("0", "1", ... unless overridden).
  virtual std::vector<std::string> action_names() const;
  // A draw from the configured initial-state distribution.
  virtual State initial_state(Rng& rng) const = 0;
  // One step of the generative model from (s, a): transition(), then a check of what it returned.
  // requires: s and a as the domain's transition() checks them (InputError otherwise).
  // ensures:  a finite reward and next state, or a NumericalError naming the domain, s, a and the
  //           values (the callers' loops prefix the step: step_at below).
  // Test hook: with APIBRM_TEST_NAN_AT_STEP=K in the environment, the K-th step of the process
  // returns a NaN first next-state variable (tests/experiments/cli_test.sh; docs/ARCHITECTURE.md).
  StepResult step(const State& s, Action a, Rng& rng) const;
  // φ(s): the state part of the kernel input z = (φ(s), ψ(a)); the raw state unless overridden.
  virtual Vector features(const State& s) const { return s; }
  // Dimension of φ(s).
  virtual int feature_dim() const { return state_dim(); }
  // The state the policy is given when it selects an action; s itself unless a domain substitutes
  // variables (the riding bicycle's ψ → ψ_goal, thesis §5.9). Bellman samples use the true state.
  virtual State acting_state(const State& s) const { return s; }
  // Whether s is absorbing: a step from it returns s, terminal, with reward 0 (absorbing below).
  // False for every state of a domain without terminal states (the chain walk).
  virtual bool is_terminal(const State&) const { return false; }
  // The law of s' given (s, a) when it is the mean plus a wrapped Gaussian N(0, variance) per
  // state feature, independent of s beyond the mean (the circle); std::nullopt for every other
  // domain. The exact expectation of the next-state term rests on it (sampling.next_state).
  struct GaussianLaw {
    State mean;
    double variance = 0.0;
  };
  virtual std::optional<GaussianLaw> next_state_law(const State&, Action) const { return std::nullopt; }
  // The exact model, for finite domains; std::nullopt for continuous ones.
  virtual std::optional<TabularMdp> tabular() const { return std::nullopt; }
  // For finite domains: the raw state of tabular index i (inverse of tabular_index).
  virtual State state_of_index(Index i) const;
  virtual Index tabular_index(const State& s) const;

 protected:
  // The domain's dynamics: one draw of (r, s') given (s, a).
  virtual StepResult transition(const State& s, Action a, Rng& rng) const = 0;
  // The checks every step() starts with: throws InputError unless s has state_dim() finite entries
  // and a is an action index.
  void check_step_input(const State& s, Action a) const;
};

// domain.step(s, a, rng), with a NumericalError prefixed by where() (e.g. "online step 41"), so that
// the message names the step of the run as well as the values.
template <class Where>
StepResult step_at(const Domain& domain, const State& s, Action a, Rng& rng, Where&& where) {
  try {
    return domain.step(s, a, rng);
  } catch (const NumericalError& e) {
    throw NumericalError(where() + ": " + e.what());
  }
}

// A terminal state absorbs: stepping from it returns it, terminal, with reward 0.
StepResult absorbing(const State& s);

// The uniform action noise of the continuous domains: U(−amplitude, amplitude), or 0 without a
// draw when amplitude is 0 (a deterministic domain leaves the generator untouched).
double uniform_noise(double amplitude, Rng& rng);

}  // namespace apibrm
