#include "core/rl/bellman_samples.h"

#include <cstring>
#include <unordered_map>

#include "core/error.h"
#include "core/names.h"

namespace apibrm {

namespace {
constexpr NameTable<Formulation, 2> kFormulations{{{Formulation::merged_sa, "merged_sa"}, {Formulation::per_transition, "per_transition"}}};
constexpr NameTable<BiasCoefficient, 2> kBiasCoefficients{
    {{BiasCoefficient::absorbing, "absorbing", "1 - gamma(1 - d_t)"}, {BiasCoefficient::thesis, "thesis", "1 - gamma"}}};
constexpr NameTable<TerminalReading, 2> kTerminalReadings{{{TerminalReading::absorbing, "absorbing"}, {TerminalReading::bootstrap, "bootstrap"}}};
constexpr NameTable<NextStateTerm, 2> kNextStateTerms{
    {{NextStateTerm::sampled, "sampled", "the thesis"}, {NextStateTerm::expectation, "expectation", "exact, the circle"}}};
constexpr NameTable<NextStatePolicy, 2> kNextStatePolicies{{{NextStatePolicy::greedy, "greedy"}, {NextStatePolicy::epsilon_greedy, "epsilon_greedy"}}};
}  // namespace

Formulation parse_formulation(const std::string& name) { return parse_name(kFormulations, name, "api.formulation"); }

std::string to_string(Formulation f) { return name_of(kFormulations, f); }

svr::Problem BellmanSamples::problem(double C, const svr::ProblemSettings& settings) const {
  require(C > 0.0, "svr.C", C, "> 0");
  svr::Problem p;
  p.target = target;
  p.bias_coef = bias_coef;
  p.box.resize(target.size());
  for (Index t = 0; t < target.size(); ++t) p.box(t) = C * static_cast<double>(count[static_cast<size_t>(t)]);
  p.settings = settings;
  return p;
}

namespace {
void append_bytes(std::string& key, const Vector& v) {
  key.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * static_cast<size_t>(v.size()));
}

void check_finite(const Transition& tr, size_t i) {
  if (!tr.state.allFinite() || !tr.next_state.allFinite() || !std::isfinite(tr.reward))
    throw InputError("transition " + std::to_string(i) + ": state, next state and reward must be finite (NaN or inf found)");
}
}  // namespace

BiasCoefficient parse_bias_coefficient(const std::string& name) { return parse_name(kBiasCoefficients, name, "svr.bias_coefficient"); }

TerminalReading parse_terminal_reading(const std::string& name) { return parse_name(kTerminalReadings, name, "api.terminal"); }

std::string to_string(BiasCoefficient b) { return name_of(kBiasCoefficients, b); }
std::string to_string(TerminalReading t) { return name_of(kTerminalReadings, t); }

NextStateTerm parse_next_state_term(const std::string& name) { return parse_name(kNextStateTerms, name, "sampling.next_state"); }

std::string to_string(NextStateTerm t) { return name_of(kNextStateTerms, t); }

NextStatePolicy parse_next_state_policy(const std::string& name) { return parse_name(kNextStatePolicies, name, "api.next_state_policy"); }

std::string to_string(NextStatePolicy p) { return name_of(kNextStatePolicies, p); }

std::unique_ptr<Policy> BellmanReadings::next_policy(std::shared_ptr<const QFunction> q, int num_actions) const {
  if (next_state == NextStatePolicy::greedy) return std::make_unique<GreedyPolicy>(std::move(q), num_actions);
  return std::make_unique<EpsilonGreedyPolicy>(std::move(q), num_actions, next_state_epsilon);
}

namespace {
// The constant π of the exact expectation, after the checks NextStateTerm::expectation needs.
Vector expectation_policy(const StateActionMap& map, const Policy& next_policy) {
  const std::string key = "sampling.next_state = \"expectation\": ";
  if (!map.law_points()) throw ConfigError(key + "needs kernel.type = \"periodic\" with law points (make_setup builds them)");
  const std::optional<Vector> pi = next_policy.constant_distribution();
  if (!pi)
    throw ConfigError(key + "the next-state policy depends on the state (API iteration 2 on), so E Φ(s', pi(s')) has no closed form; "
                      "set api.iterations = 1 (pi_0 = greedy(Q_0 = 0) = action 0)");
  return *pi;
}

// The next-state terms of one transition, coefficient −γ π(a′)·w each, at s′ or at the law of s′.
void append_next_terms(const Transition& tr, const StateActionMap& map, const Vector& pi, double gamma, double w, bool law,
                       BellmanExpansionBuilder& builder, std::vector<std::pair<Index, double>>& terms) {
  std::optional<Domain::GaussianLaw> g;
  if (law) {
    g = map.domain().next_state_law(tr.state, tr.action);
    if (!g) throw ConfigError("sampling.next_state = \"expectation\": domain \"" + map.domain().name() + "\" has no closed-form next-state law");
  }
  for (int a = 0; a < map.num_actions(); ++a)
    if (pi(a) > 0.0) terms.emplace_back(builder.point(law ? map.law_point(g->mean, a) : map(tr.next_state, a)), -gamma * pi(a) * w);
}
}  // namespace

BellmanSamples build_bellman_samples(const Dataset& data, const StateActionMap& map, const Policy& next_policy,
                                     double gamma, Formulation formulation, const BellmanReadings& readings) {
  if (data.empty()) throw ConfigError("api: empty data set: at least one transition is needed");
  require(gamma >= 0.0 && gamma < 1.0, "domain.gamma", gamma, "in [0, 1)");
  const bool law = readings.next_term == NextStateTerm::expectation;
  const Vector law_pi = law ? expectation_policy(map, next_policy) : Vector();
  // Group transitions: by the whole transition (per_transition) or by (s, a) (merged_sa).
  std::unordered_map<std::string, size_t> group_of;
  std::vector<std::vector<size_t>> groups;
  for (size_t i = 0; i < data.size(); ++i) {
    const Transition& tr = data[i];
    check_finite(tr, i);
    std::string key;
    append_bytes(key, tr.state);
    key.append(reinterpret_cast<const char*>(&tr.action), sizeof tr.action);
    if (formulation == Formulation::per_transition) {
      key.append(reinterpret_cast<const char*>(&tr.reward), sizeof tr.reward);
      if (!law) append_bytes(key, tr.next_state);  // the exact term does not depend on s′_t
      key.push_back(tr.terminal ? 'T' : 'N');
    }
    auto [it, inserted] = group_of.try_emplace(std::move(key), groups.size());
    if (inserted) groups.emplace_back();
    groups[it->second].push_back(i);
  }

  BellmanExpansionBuilder builder(map.dim());
  BellmanSamples out;
  out.target.resize(static_cast<Index>(groups.size()));
  out.count.reserve(groups.size());
  // The next-state policy is evaluated once per distinct next state.
  std::unordered_map<std::string, Vector> pi_cache;
  std::vector<double> boot_fraction;
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto& members = groups[g];
    const Transition& first = data[members.front()];
    const double w = 1.0 / static_cast<double>(members.size());
    std::vector<std::pair<Index, double>> terms;
    terms.emplace_back(builder.point(map(first.state, first.action)), 1.0);
    double reward_sum = 0.0;
    size_t bootstrapped = 0;
    for (size_t i : members) {
      const Transition& tr = data[i];
      reward_sum += tr.reward;
      if (!readings.bootstraps(tr.terminal)) continue;  // Q(terminal, ·) = 0: no bootstrap term
      ++bootstrapped;
      if (law) {
        append_next_terms(tr, map, law_pi, gamma, w, true, builder, terms);
        continue;
      }
      std::string skey;
      append_bytes(skey, tr.next_state);
      auto it = pi_cache.find(skey);
      if (it == pi_cache.end()) it = pi_cache.emplace(std::move(skey), next_policy.distribution(tr.next_state)).first;
      append_next_terms(tr, map, it->second, gamma, w, false, builder, terms);
    }
    // per_transition groups hold identical transitions: the average is the transition itself.
    out.target(static_cast<Index>(g)) = reward_sum * w;
    boot_fraction.push_back(static_cast<double>(bootstrapped) * w);
    out.count.push_back(static_cast<Index>(members.size()));
    builder.add_sample(terms);
  }
  out.expansion = std::move(builder).build();
  out.bias_coef.resize(static_cast<Index>(groups.size()));
  for (Index t = 0; t < out.bias_coef.size(); ++t)
    out.bias_coef(t) = readings.bias_coefficient(boot_fraction[static_cast<size_t>(t)], gamma);
  return out;
}

}  // namespace apibrm
