#include "core/mdp/domain.h"

#include <random>

#include <stdexcept>

#include "core/error.h"

namespace apibrm {

std::vector<std::string> Domain::action_names() const {
  std::vector<std::string> names;
  for (int a = 0; a < num_actions(); ++a) names.push_back(std::to_string(a));
  return names;
}

void Domain::check_step_input(const State& s, Action a) const {
  if (s.size() != state_dim() || !s.allFinite()) {
    std::string names;
    for (const auto& n : state_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(name() + ": the state must be " + std::to_string(state_dim()) + " finite numbers (" + names + ")");
  }
  if (a < 0 || a >= num_actions())
    throw InputError(name() + ": action " + std::to_string(a) + " is not in 0.." + std::to_string(num_actions() - 1));
}

StepResult absorbing(const State& s) {
  StepResult out;
  out.next_state = s;
  out.terminal = true;
  return out;
}

State Domain::state_of_index(Index) const {
  throw std::logic_error(name() + " is not a finite domain");
}

Index Domain::tabular_index(const State&) const {
  throw std::logic_error(name() + " is not a finite domain");
}

double uniform_noise(double amplitude, Rng& rng) {
  if (amplitude <= 0) return 0.0;
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  return u(rng);
}

}  // namespace apibrm
