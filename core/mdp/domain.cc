#include "core/mdp/domain.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/error.h"
#include "core/text.h"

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

namespace {

// APIBRM_TEST_NAN_AT_STEP=K: the K-th step of the process (0 or unset: none) is made to return NaN.
long fault_step() {
  static const long k = [] {
    const char* v = std::getenv("APIBRM_TEST_NAN_AT_STEP");
    return v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  return k;
}

std::string numbers(const Vector& v) {
  std::string out;
  for (Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + fmt(v(i));
  return "(" + out + ")";
}

}  // namespace

StepResult Domain::step(const State& s, Action a, Rng& rng) const {
  StepResult r = transition(s, a, rng);
  if (const long k = fault_step(); k > 0) {
    static std::atomic<long> calls{0};
    if (++calls == k && r.next_state.size() > 0) r.next_state(0) = std::numeric_limits<double>::quiet_NaN();
  }
  if (!std::isfinite(r.reward) || !r.next_state.allFinite())
    throw NumericalError(name() + ": the step from state " + numbers(s) + " with action " + std::to_string(a) + " gave reward " +
                         fmt(r.reward) + " and next state " + numbers(r.next_state));
  return r;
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
