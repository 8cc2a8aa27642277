#include "config/option_fields.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace apibrm {

namespace {

// A field whose member is reached by `ref`; the default is read from S{}.
template <class S, class T>
Field<S> field(const std::string& key, KeyType type, std::function<T&(S&)> ref, const std::string& meaning) {
  S defaults{};
  const T fallback = ref(defaults);
  ConfigValue v;
  if constexpr (std::is_same_v<T, bool>) v = fallback;
  else v = static_cast<double>(fallback);
  return {{key, type, v, meaning}, [key, type, ref](const Config& c, S& s) {
            if constexpr (std::is_same_v<T, bool>) ref(s) = c.boolean(key);
            else if (type == KeyType::integer) ref(s) = static_cast<T>(c.integer(key));
            else ref(s) = static_cast<T>(c.number(key));
          }};
}

// An enum member read from a string with parse and written with print.
template <class S, class E>
Field<S> choice(const std::string& key, std::function<E&(S&)> ref, E (*parse)(const std::string&),
                std::string (*print)(E), const std::string& meaning) {
  S defaults{};
  return {{key, KeyType::string, print(ref(defaults)), meaning},
          [key, ref, parse](const Config& c, S& s) { ref(s) = parse(c.string(key)); }};
}

constexpr double kMb = 1024.0 * 1024.0;

}  // namespace

const std::vector<Field<ApiBrmOptions>>& api_fields() {
  using O = ApiBrmOptions;
  static const std::vector<Field<O>> t = {
      field<O, int>("api.iterations", KeyType::integer, [](O& o) -> int& { return o.iterations; },
                    "K, the number of policy iterations of offline API-BRMe (Algorithm 1)"),
      choice<O, PolicyEvaluationSolver>("api.solver", [](O& o) -> PolicyEvaluationSolver& { return o.solver; }, parse_solver,
                                        to_string,
                                        "offline policy evaluation: batch (SMO from scratch), incremental (exact path), primal "
                                        "(finite Newton on the loss l_{eps,Delta}, §3.13) or low_rank (the primal on at most "
                                        "online.rank landmarks, kept across iterations)"),
      {{"svr.delta", KeyType::number, 0.0,
        "Delta of the primal solvers' loss l_{eps,Delta} (api.solver = primal or low_rank, online.solver = low_rank): > svr.epsilon and finite "
        "(apibrm svr --delta inf gives the quadratic-insensitive loss); 0: svr.epsilon + 0.001"},
       [](const Config& c, O& o) {
         const double d = c.number("svr.delta");
         if (d == 0.0) o.primal.delta.reset();
         else o.primal.delta = d;
       }},
      field<O, double>("svr.tolerance", KeyType::number, [](O& o) -> double& { return o.smo.tolerance; },
                       "SMO's stopping tolerance on the max-violating pair (LIBSVM's -e)"),
      field<O, bool>("svr.shrinking", KeyType::boolean, [](O& o) -> bool& { return o.smo.shrinking; },
                     "SMO's shrinking heuristic (LIBSVM's -h)"),
      {{"svr.cache_mb", KeyType::number, static_cast<double>(svr::SmoSettings{}.cache_bytes) / kMb,
        "SMO's kernel row cache in MB (LIBSVM's -m); Gram matrices that fit are stored whole"},
       [](const Config& c, O& o) {
         const double mb = c.number("svr.cache_mb");
         require(mb >= 1.0 && mb <= 1.0e6, "svr.cache_mb", mb, "in [1, 1e6]");
         o.smo.cache_bytes = static_cast<std::size_t>(mb * kMb);
         o.primal.cache_bytes = o.smo.cache_bytes;
       }},
      field<O, long>("svr.max_iterations", KeyType::integer, [](O& o) -> long& { return o.smo.max_iterations; },
                     "SMO's iteration cap (0: max(10^7, 200 n), as LIBSVM)"),
  };
  return t;
}

const std::vector<Field<PolicyEvaluationSettings>>& evaluation_fields() {
  using S = PolicyEvaluationSettings;
  static const std::vector<Field<S>> t = {
      field<S, double>("svr.C", KeyType::number, [](S& s) -> double& { return s.C; },
                       "the box bound C per transition (lambda = 1/(2nC), §3.5); merged samples get C_i = n_i C"),
      field<S, double>("svr.epsilon", KeyType::number, [](S& s) -> double& { return s.problem.epsilon; },
                       "the width epsilon of the insensitive tube"),
      field<S, bool>("svr.bias", KeyType::boolean, [](S& s) -> bool& { return s.problem.use_bias; },
                     "a bias term b, entering each residual as c_t b (DEVIATIONS K1)"),
      choice<S, BiasCoefficient>("svr.bias_coefficient", [](S& s) -> BiasCoefficient& { return s.readings.bias; },
                                 parse_bias_coefficient, to_string,
                                 "c_t in front of b: absorbing, 1 - gamma(1 - d_t) (DEVIATIONS K1), or thesis, 1 - gamma on every sample (eqs. 3.45-3.52)"),
      choice<S, TerminalReading>("api.terminal", [](S& s) -> TerminalReading& { return s.readings.terminal; },
                                 parse_terminal_reading, to_string,
                                 "after a terminal transition: absorbing (no next-state term, Q = 0) or bootstrap (the term kept; DEVIATIONS K9)"),
      choice<S, NextStatePolicy>("api.next_state_policy", [](S& s) -> NextStatePolicy& { return s.readings.next_state; },
                                 parse_next_state_policy, to_string,
                                 "the policy in the next-state term: greedy, or epsilon_greedy (averaged over a'; online: frozen at arrival, DEVIATIONS I6)"),
      choice<S, NextStateTerm>("sampling.next_state", [](S& s) -> NextStateTerm& { return s.readings.next_term; },
                               parse_next_state_term, to_string,
                               "the next-state term of the Bellman feature: sampled (the thesis), or expectation (exact, the circle with kernel.type = periodic, api.iterations = 1; DEVIATIONS T15)"),
      field<S, double>("api.next_state_epsilon", KeyType::number, [](S& s) -> double& { return s.readings.next_state_epsilon; },
                       "the epsilon of api.next_state_policy = epsilon_greedy"),
      field<S, long>("svr.refactor_every", KeyType::integer, [](S& s) -> long& { return s.incremental.refactor_every; },
                     "incremental solver: check R against B every this many changes of S, refactorise if off"),
  };
  return t;
}

const std::vector<Field<OnlineOptions>>& online_fields() {
  using O = OnlineOptions;
  static const std::vector<Field<O>> t = {
      field<O, long>("online.steps", KeyType::integer, [](O& o) -> long& { return o.steps; }, "transitions collected online"),
      field<O, long>("online.episode_length", KeyType::integer, [](O& o) -> long& { return o.episode_length; },
                     "the longest learning episode (an episode also ends at a terminal state)"),
      field<O, long>("online.policy_period", KeyType::integer, [](O& o) -> long& { return o.policy_period; },
                     "K_P: the greedy policy is refreshed every K_P steps"),
      field<O, double>("online.explore_start", KeyType::number, [](O& o) -> double& { return o.explore_start; },
                       "Method-2: epsilon_0 of the epsilon-greedy behaviour"),
      field<O, double>("online.explore_end", KeyType::number, [](O& o) -> double& { return o.explore_end; },
                       "epsilon_inf, reached at online.explore_end_step (Method-3: the exploiting trials' epsilon)"),
      field<O, long>("online.explore_end_step", KeyType::integer, [](O& o) -> long& { return o.explore_end_step; },
                     "T: the step at which epsilon reaches epsilon_inf (geometric decay)"),
      field<O, long>("online.growth_period", KeyType::integer, [](O& o) -> long& { return o.growth_period; },
                     "K_e: Method-3 alternates exploring and exploiting trials of this many steps"),
      field<O, long>("online.initial_episodes", KeyType::integer, [](O& o) -> long& { return o.initial_episodes; },
                     "D_0: random episodes solved in batch and loaded as the warm start"),
      field<O, long>("online.repair_every", KeyType::integer, [](O& o) -> long& { return o.repair_every; },
                     "recompute every margin exactly every this many steps (0: never)"),
      choice<O, OnlineSolver>("online.solver", [](O& o) -> OnlineSolver& { return o.solver; }, parse_online_solver, to_string,
                              "exact (the incremental solver, the batch solution after every sample), tolerance "
                              "(re-solved to online.tolerance at every policy period) or low_rank (Q on at most "
                              "online.rank landmarks, the primal with l_{eps,Delta} by warm-started Newton steps)"),
      field<O, long>("online.rank", KeyType::integer, [](O& o) -> long& { return o.low_rank.rank; },
                     "low_rank (online.solver or api.solver): the most landmarks m (pivoted Cholesky over the points as they arrive)"),
      field<O, double>("online.rank_tolerance", KeyType::number, [](O& o) -> double& { return o.low_rank.pivot_tolerance; },
                       "low_rank: a point becomes a landmark while its squared feature-space distance from the "
                       "landmarks' span exceeds this (and fewer than online.rank are taken)"),
      choice<O, svr::LandmarkRule>("online.landmarks", [](O& o) -> svr::LandmarkRule& { return o.low_rank.landmarks; },
                                   svr::parse_landmark_rule, svr::to_string,
                                   "low_rank: once there are online.rank landmarks, arrival keeps them (a basis of the "
                                   "earliest data) and reselect chooses them again by pivoted Cholesky over all the "
                                   "samples' points each time the arrivals since the last choice double"),
      field<O, double>("online.tolerance", KeyType::number, [](O& o) -> double& { return o.decomposition.tolerance; },
                       "the tolerance solver's max-violating-pair gap at every policy period (LIBSVM's -e)"),
      field<O, long>("online.max_working", KeyType::integer, [](O& o) -> long& { return o.decomposition.max_working; },
                     "the tolerance solver's largest working set (solved as one dense block)"),
      field<O, bool>("online.check_exact", KeyType::boolean, [](O& o) -> bool& { return o.check_exact; },
                     "tolerance or low_rank solver: run the exact one on the same samples too; learning_curve.csv's "
                     "exact_q_gap, the manifest's exact_agreement_last (greedy actions on the evaluation states)"),
  };
  return t;
}

const std::vector<Field<LspiSettings>>& lspi_fields() {
  using S = LspiSettings;
  static const std::vector<Field<S>> t = {
      field<S, double>("lspi.lambda", KeyType::number, [](S& s) -> double& { return s.lambda; },
                       "LSPI / LSBRM: the ridge lambda of A + lambda I (dlib's default)"),
      field<S, int>("lspi.iterations", KeyType::integer, [](S& s) -> int& { return s.max_iterations; },
                    "LSPI / LSBRM: the most policy iterations"),
      field<S, double>("lspi.tolerance", KeyType::number, [](S& s) -> double& { return s.tolerance; },
                       "LSPI / LSBRM: stop when |w_k - w_(k-1)| is at most this (or the greedy next actions are unchanged)"),
  };
  return t;
}

const std::vector<Field<FqiSettings>>& fqi_fields() {
  using S = FqiSettings;
  static const std::vector<Field<S>> t = {
      field<S, int>("fqi.iterations", KeyType::integer, [](S& s) -> int& { return s.iterations; },
                    "fitted Q iteration: N, the number of iterations Q_k = fit(r + gamma max_a Q_(k-1))"),
      field<S, int>("fqi.trees", KeyType::integer, [](S& s) -> int& { return s.trees.trees; }, "extra trees: M, trees per ensemble"),
      field<S, int>("fqi.k", KeyType::integer, [](S& s) -> int& { return s.trees.k; },
                    "extra trees: K, random candidate inputs per split (0: every input, Ernst et al.'s choice)"),
      field<S, int>("fqi.n_min", KeyType::integer, [](S& s) -> int& { return s.trees.n_min; },
                    "extra trees: the smallest node that is split"),
  };
  return t;
}

const std::vector<Field<QLearningSettings>>& q_learning_fields() {
  using S = QLearningSettings;
  static const std::vector<Field<S>> t = {
      field<S, double>("q_learning.step_size", KeyType::number, [](S& s) -> double& { return s.step_size; },
                       "Q-learning: the step size alpha of w += alpha delta phi(s, a)"),
      field<S, long>("q_learning.replay_size", KeyType::integer, [](S& s) -> long& { return s.replay_size; },
                     "Q-learning: experience replay over the last this many transitions (0: no replay)"),
      field<S, int>("q_learning.replay_updates", KeyType::integer, [](S& s) -> int& { return s.replay_updates; },
                    "Q-learning: replayed transitions per step, drawn uniformly from the buffer"),
  };
  return t;
}

// The keys of the parametric baselines' architecture (config/baseline_options.h has the defaults).
std::vector<KeySpec> basis_keys() {
  using V = std::vector<double>;
  return {
      {"lspi.basis", KeyType::string, std::string("auto"),
       "auto (polynomial on the chain walk, rbf_grid elsewhere), polynomial, rbf_grid, grid (the one-hot cell of the same grid) or bilinear (multilinear interpolation on its nodes): the features of every action"},
      {"lspi.degree", KeyType::integer, 2.0, "polynomial basis: 1, s, ..., s^degree of each variable"},
      {"lspi.variables", KeyType::list, V{}, "the state variables the basis reads, by index (empty: the domain's default)"},
      {"lspi.rbf_low", KeyType::list, V{}, "rbf_grid: the grid's low corner, one entry per variable (empty: the domain's default)"},
      {"lspi.rbf_high", KeyType::list, V{}, "rbf_grid: the grid's high corner"},
      {"lspi.rbf_counts", KeyType::list, V{}, "rbf_grid: centres per variable"},
      {"lspi.rbf_widths", KeyType::list, V{}, "rbf_grid: the Gaussians' widths per variable (empty: the grid spacing)"},
  };
}

// The keys that configure the run itself rather than a learner struct: their defaults are the
// thesis' chain-walk set-up of §5.5 (1000 samples from 50 episodes of 20 random actions, σ = 1).
std::vector<KeySpec> run_keys() {
  using V = std::vector<double>;
  return {
      {"experiment.name", KeyType::string, std::string("chain_walk_8"), "the run's name (the default folder runs/NAME-seedN)"},
      {"experiment.method", KeyType::string, std::string("offline"),
       "offline (Method-1, Algorithm 1), online (Method-2, Algorithm 3) or growth (Method-3)"},
      {"experiment.algorithm", KeyType::string, std::string("api_brm"),
       "the learner: api_brm (every method), lspi (offline, online), lsbrm, fqi_extra_trees (offline), q_learning (online; docs/REFERENCE.md, \"Baselines\")"},
      {"experiment.seed", KeyType::integer, 1.0, "the seed of every random stream of the run"},
      {"domain.name", KeyType::string, std::string("chain_walk"), "a registered domain; other domain.* keys are its parameters"},
      {"sampling.episodes", KeyType::integer, 50.0, "offline: random episodes of the behaviour policy"},
      {"sampling.steps", KeyType::integer, 20.0, "offline: steps per episode (and the episode length of the checks' data)"},
      {"sampling.behaviour", KeyType::string, std::string("uniform"), "offline: the behaviour policy (uniform)"},
      {"sampling.next_state_draws", KeyType::integer, 1.0,
       "offline and check rate: next states drawn per (s, a) from the generative model, averaged in the Bellman feature (merged_sa; 1: the thesis' one sample)"},
      {"sampling.transitions", KeyType::string, std::string(""),
       "offline: learn from this transitions.csv instead of collecting (empty: collect episodes)"},
      {"kernel.type", KeyType::string, std::string("rbf"),
       "the base kernel on z = (phi(s), psi(a)): rbf (§5.4) or periodic (k_b on the circle, per action; REFERENCE \"Kernels\")"},
      {"kernel.sigma", KeyType::number, 1.0, "the RBF width sigma of the base kernel on z = (phi(s), psi(a))"},
      {"kernel.sigma_reading", KeyType::string, std::string("weight"),
       "weight: kappa = exp(-1/2 sigma^2 |z - z'|^2), as printed (line 7914); bandwidth: exp(-|z - z'|^2 / (2 sigma^2)) (DEVIATIONS K10)"},
      {"kernel.weights", KeyType::list, V{}, "per-component inverse widths of z instead of sigma (one per component)"},
      {"kernel.action_encoding", KeyType::string, std::string("index"), "psi(a): index (a + 1) or one_hot"},
      {"kernel.b", KeyType::number, 2.0,
       "periodic: k_b(t) = 1 + 2 sum_j j^-b cos 2 pi j t, b in (1, 16] (closed form for even b; alpha = 1/b)"},
      {"kernel.terms", KeyType::integer, 1000.0, "periodic, b not even: the series' terms J (error <= 2 J^(1-b)/(b-1))"},
      {"api.formulation", KeyType::string, std::string("auto"),
       "auto (merged_sa on finite domains, per_transition otherwise), merged_sa (§3.11) or per_transition"},
      {"evaluation.grid_low", KeyType::list, V{}, "continuous: the score's initial-state grid, low corner (empty: the domain's)"},
      {"evaluation.grid_high", KeyType::list, V{}, "the grid's high corner"},
      {"evaluation.grid_counts", KeyType::list, V{}, "the grid's points per state variable"},
      {"evaluation.runs", KeyType::integer, 0.0, "Monte-Carlo episodes per initial state (0: the domain's)"},
      {"evaluation.max_steps", KeyType::integer, 0.0, "the score's episode cap (0: the domain's)"},
      {"evaluation.every", KeyType::integer, 0.0, "score the greedy policy every this many steps (0: only at the end)"},
      {"evaluation.every_iteration", KeyType::boolean, false,
       "offline, continuous: score greedy(Q_k) after every policy iteration (iterations.csv; the final streams)"},
      {"output.snapshot_times", KeyType::list, V{10, 50, 200}, "simulated seconds of the policy_grid_T.csv snapshots"},
      {"output.slice_low", KeyType::list, V{}, "the 2-D slice of the grid tables, low corner (empty: the domain's)"},
      {"output.slice_high", KeyType::list, V{}, "the slice's high corner"},
      {"output.slice_counts", KeyType::list, V{}, "the slice's points per state variable"},
      {"output.trajectory_start", KeyType::list, V{}, "trajectory.csv's initial state (empty: the domain's)"},
      {"output.trajectory_steps", KeyType::integer, 0.0, "trajectory.csv's length cap (0: the domain's)"},
      {"output.trials", KeyType::boolean, true, "write trials.csv (every learning transition)"},
      {"checkpoint.every_steps", KeyType::integer, 0.0,
       "online API-BRMe: save the whole run to OUT.checkpoint at the first policy refresh this many transitions after the last (0: never); apibrm run --resume OUT continues it. Not part of config_hash"},
      {"checkpoint.every_s", KeyType::number, 0.0,
       "the same every this many seconds of wall time (0: never); other runs ignore both keys"},
  };
}

const std::vector<KeySpec>& config_keys() {
  static const std::vector<KeySpec> keys = [] {
    std::vector<KeySpec> k = run_keys();
    for (const auto& f : api_fields()) k.push_back(f.spec);
    for (const auto& f : evaluation_fields()) k.push_back(f.spec);
    for (const auto& f : online_fields()) k.push_back(f.spec);
    for (const auto& f : lspi_fields()) k.push_back(f.spec);
    for (const KeySpec& b : basis_keys()) k.push_back(b);
    for (const auto& f : fqi_fields()) k.push_back(f.spec);
    for (const auto& f : q_learning_fields()) k.push_back(f.spec);
    return k;
  }();
  return keys;
}

std::string type_name(KeyType t) {
  switch (t) {
    case KeyType::boolean: return "a boolean (true/false)";
    case KeyType::number: return "a number";
    case KeyType::integer: return "an integer";
    case KeyType::string: return "a string";
    case KeyType::list: return "an array of numbers";
  }
  return "?";
}

std::string toml_text(const ConfigValue& v) {
  auto number = [](double d) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%g", d);
    return std::string(buf);
  };
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const double* d = std::get_if<double>(&v)) return number(*d);
  if (const std::string* s = std::get_if<std::string>(&v)) return "\"" + *s + "\"";
  std::string out = "[";
  for (double d : std::get<std::vector<double>>(v)) out += (out.size() > 1 ? ", " : "") + number(d);
  return out + "]";
}

}  // namespace apibrm
