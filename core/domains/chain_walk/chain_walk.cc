#include "core/domains/chain_walk/chain_walk.h"

#include <algorithm>
#include <cmath>

#include "core/domains/domain_spec.h"
#include "core/error.h"

namespace apibrm {

ChainWalk::Options ChainWalk::Options::variant_defaults(const std::string& variant) {
  Options o;
  o.variant = variant;
  if (variant == "thesis8") {
    o.states = 8;
    o.reward_states = {2, 3, 4, 5, 6, 7};
  } else if (variant == "lspi4") {
    o.states = 4;
    o.reward_states = {2, 3};
  } else if (variant == "lspi20") {
    o.states = 20;
    o.reward_states = {1, 20};
  } else if (variant == "lspi50") {
    o.states = 50;
    o.reward_states = {10, 41};
  } else {
    throw ConfigError("domain.variant = \"" + variant + "\": must be one of thesis8, lspi4, lspi20, lspi50");
  }
  return o;
}

ChainWalk::Options ChainWalk::Options::from_params(const DomainParams& p) {
  Options o = variant_defaults(param_string(p, "variant", "thesis8"));
  const double states = param_number(p, "states", o.states);
  require(states == std::floor(states) && states >= 2 && states <= 1e6, "domain.states", states,
          "an integer in [2, 1e6]");
  o.states = static_cast<int>(states);
  if (p.count("states") && !p.count("reward_states") && !p.count("variant")) {
    // A custom length with the thesis' rule: +1 inside, 0 at the two ends.
    o.reward_states.clear();
    for (int s = 2; s < o.states; ++s) o.reward_states.push_back(s);
  }
  if (p.count("reward_states")) {
    o.reward_states.clear();
    for (double v : param_list(p, "reward_states", {})) {
      require(v == std::floor(v) && v >= 1 && v <= o.states, "domain.reward_states", v,
              "state numbers in [1, states]");
      o.reward_states.push_back(static_cast<int>(v));
    }
  }
  o.noise = param_number(p, "noise", o.noise);
  o.gamma = param_number(p, "gamma", o.gamma);
  const double init = param_number(p, "initial_state", o.initial_state);
  require(init == std::floor(init) && init >= 0 && init <= o.states, "domain.initial_state", init,
          "0 (uniform) or a state number in [1, states]");
  o.initial_state = static_cast<int>(init);
  o.validate();
  return o;
}

void ChainWalk::Options::validate() const {
  require(states >= 2, "domain.states", states, ">= 2");
  require(noise >= 0.0 && noise <= 1.0, "domain.noise", noise, "a probability in [0, 1]");
  require(gamma >= 0.0 && gamma < 1.0, "domain.gamma", gamma, "in [0, 1)");
  for (int s : reward_states) require(s >= 1 && s <= states, "domain.reward_states", s, "in [1, states]");
}

ChainWalk::ChainWalk() : ChainWalk(Options()) {}

ChainWalk::ChainWalk(Options options) : options_(std::move(options)) { options_.validate(); }

double ChainWalk::reward(int state_number) const {
  const auto& rs = options_.reward_states;
  return std::find(rs.begin(), rs.end(), state_number) != rs.end() ? 1.0 : 0.0;
}

State ChainWalk::initial_state(Rng& rng) const {
  State s(1);
  if (options_.initial_state > 0) {
    s(0) = options_.initial_state;
  } else {
    std::uniform_int_distribution<int> uniform(1, options_.states);
    s(0) = uniform(rng);
  }
  return s;
}

Index ChainWalk::tabular_index(const State& s) const {
  const double v = s(0);
  if (!(v >= 1 && v <= options_.states) || v != std::floor(v))
    throw InputError("chain_walk: state " + std::to_string(v) + " is not a state number in [1, " +
                     std::to_string(options_.states) + "]");
  return static_cast<Index>(v) - 1;
}

State ChainWalk::state_of_index(Index i) const {
  State s(1);
  s(0) = static_cast<double>(i + 1);
  return s;
}

StepResult ChainWalk::transition(const State& s, Action a, Rng& rng) const {
  const int current = static_cast<int>(tabular_index(s)) + 1;
  if (a != 0 && a != 1) throw InputError("chain_walk: action " + std::to_string(a) + " is not 0 (L) or 1 (R)");
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int intended = a == 1 ? +1 : -1;
  const int move = u01(rng) < options_.noise ? -intended : intended;
  StepResult out;
  out.reward = reward(current);
  out.next_state = State::Constant(1, std::clamp(current + move, 1, options_.states));
  out.terminal = false;
  return out;
}

Vector ChainWalk::features(const State& s) const {
  Vector phi = Vector::Zero(options_.states);
  phi(tabular_index(s)) = 1.0;
  return phi;
}

std::optional<TabularMdp> ChainWalk::tabular() const {
  const Index n = options_.states;
  std::vector<Matrix> p(2, Matrix::Zero(n, n));
  Matrix r(n, 2);
  for (Index i = 0; i < n; ++i) {
    for (int a = 0; a < 2; ++a) {
      const Index intended = std::clamp<Index>(i + (a == 1 ? 1 : -1), 0, n - 1);
      const Index opposite = std::clamp<Index>(i + (a == 1 ? -1 : 1), 0, n - 1);
      p[static_cast<size_t>(a)](i, intended) += 1.0 - options_.noise;
      p[static_cast<size_t>(a)](i, opposite) += options_.noise;
      r(i, a) = reward(static_cast<int>(i) + 1);
    }
  }
  return TabularMdp(std::move(p), std::move(r), options_.gamma);
}


DomainSpec chain_walk_spec() {
  return {"chain_walk",
          "thesis §5.5 (lines 8009-8064); Lagoudakis & Parr 2003, §9.1",
          {{"variant", "thesis8", "", "thesis8 (8 states, +1 at 2..7), lspi4, lspi20 or lspi50: the defaults of the other keys"},
           {"states", "8", "", "the number of states N"},
           {"reward_states", "[2, 3, 4, 5, 6, 7]", "", "the states (1-based) with reward +1"},
           {"noise", "0.1", "", "the probability that a move goes the opposite way (thesis P_f)"},
           {"gamma", "0.9", "", "the discount factor"},
           {"initial_state", "0", "", "the fixed initial state number; 0: uniform over 1..N"}},
          [](const DomainParams& p) -> std::unique_ptr<Domain> { return std::make_unique<ChainWalk>(ChainWalk::Options::from_params(p)); },
          std::nullopt};
}

}  // namespace apibrm
