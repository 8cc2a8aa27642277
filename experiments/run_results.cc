#include "experiments/run_results.h"

#include <cmath>

#include "core/rl/result_columns.h"
#include "core/svr/info_columns.h"

namespace apibrm::experiments {

namespace {
ColumnDoc doc_of(const auto& column) { return {column.name, column.unit, column.meaning}; }
ColumnDoc last(const ColumnDoc& d) { return {d.name + "_last", d.unit, "the last policy evaluation's " + d.meaning}; }
}  // namespace

const ResultFields& result_fields() {
  const ResultDocs& d = result_docs();
  const svr::InfoColumns& s = svr::info_columns();
  static const ResultFields f{
      {"learned_policy", "", "finite domains: the greedy policy π̂ = greedy(Q̂), one action name per state"},
      {"optimal_policy", "", "finite domains: π* (exact, ties to the lowest action)"},
      d.loss,
      {"max_abs_q_error", "", "finite domains: max_(s,a) |Q̂ − Q^π̂|, exact"},
      {"max_abs_q_error_at", "", "where that maximum is: {state, action}"},
      d.score, d.balancing_steps, d.survived_fraction, d.goal_fraction,
      {"evaluation_states", "", "the initial states S₀ of the evaluation grid"},
      {"evaluation_runs", "", "the episodes per initial state"},
      {"evaluation_max_steps", "steps", "the evaluation episodes' step cap"},
      {"trajectory_steps", "steps", "the greedy trajectory's length (trajectory.csv)"},
      {"trajectory_terminal", "", "whether the trajectory ended in a terminal state"},
      {"trajectory_goal", "", "whether the trajectory reached the goal"},
      {"trajectory_return", "", "the trajectory's discounted return"},
      d.transitions,
      {"episodes", "", "the learning episodes started"},
      last(d.samples), last(doc_of(s.n_support)), last(doc_of(s.n_margin)), last(doc_of(s.n_error)),
      {"support_fraction_last", "", "n_support_last / samples_last"},
      {"margin_fraction_last", "", "n_margin_last / samples_last"},
      last(doc_of(s.kkt_violation)),
      {"solver_status", "", "the last policy evaluation's " + s.status.meaning},
      {"rank_last", "", "the low-rank solver: the landmarks of the last policy evaluation"},
      {"formulation", "", "api.formulation: how the Bellman samples are built"},
      {"api_solver", "", "offline: \"low_rank\" when api.solver = \"low_rank\" (absent otherwise)"},
      {"online_solver", "", "online.solver"},
      {"exact_q_gap_last", "", "online.check_exact: learning_curve.csv's exact_q_gap at the last report"},
      {"exact_agreement_last", "", "online.check_exact: the fraction of the evaluation states where the greedy action is the exact solver's"},
      {"exact_agreement_visited_last", "", "online.check_exact: that fraction over the states the learner visited"},
      {"algorithm", "", "experiment.algorithm (a baseline run's manifest, the model files, comparison.csv)"},
      {"iterations", "", "the baseline's iterations run"},
      {"stop", "", "why the baseline stopped"},
      {"model_size", "", "the model's size: a baseline's weights or tree nodes (comparison.csv: API-BRMε's support vectors)"},
      {"diverged_at_step", "", "Q-learning: the step at which the weights diverged (0: never)"},
  };
  return f;
}

const TimingFields& timing_fields() {
  static const TimingFields t{
      result_docs().wall_s,
      {"sampling_s", "s", "collecting the data (offline runs)"},
      {"learning_s", "s", "learning: every policy iteration (offline runs)"},
      {"kernel_build_s", "s", "API-BRMε: building the Bellman samples and kernels, over the iterations"},
      {"svr_solve_s", "s", "API-BRMε: the SVR solves, over the iterations"},
      {"peak_memory_kb", "kB", "the process' peak resident memory (a top-level field of the manifest)"},
  };
  return t;
}

const CheckResultFields& check_result_fields() {
  static const CheckResultFields c{
      {"rows", "", "check bound, concentrability: one object per row of the check's CSV, keyed by its columns (check "
                   "coverage's results are that array itself)"},
      {"claims", "", "check claims: one object per claim (claim, statement, verdict: claims.csv's names)"},
      {"variables", "", "check mixing: the path's columns (mixing_fit.csv's fields beside it)"},
      {"r_max", "", "check bound: R_max, the largest |reward| (1 when every reward is 0)"},
      {"discounted_series_finest", "", "check concentrability: Σ_m γ^m ĉ(m) at the finest partition (a lower bound)"},
      {"bellman_residual_slope", "", "check rate: rate_fit.csv's bellman_residual_l2 slope"},
      {"bellman_residual_slope_ci", "", "check rate: its interval, [ci_low, ci_high]"},
      {"exact_residuals", "", "check rate: whether the residuals are exact (a finite domain)"},
      {"loss_slope", "", "check rate: rate_fit.csv's loss slope, where the loss is measured"},
      {"reference_error", "", "check rate with --reference-nodes: mean |Q*_grid − Q*_coarse| over ρ"},
      {"h_norm2", "", "check rate: ‖Q^{π₀}‖²_H of the λ_n rule"},
  };
  return c;
}

std::vector<ColumnDoc> result_field_list() {
  const ResultFields& f = result_fields();
  return {f.learned_policy, f.optimal_policy, f.loss, f.max_abs_q_error, f.max_abs_q_error_at, f.score, f.balancing_steps,
          f.survived_fraction, f.goal_fraction, f.evaluation_states, f.evaluation_runs, f.evaluation_max_steps,
          f.trajectory_steps, f.trajectory_terminal, f.trajectory_goal, f.trajectory_return, f.transitions, f.episodes,
          f.samples_last, f.n_support_last, f.n_margin_last, f.n_error_last, f.support_fraction_last, f.margin_fraction_last,
          f.kkt_violation_last, f.solver_status, f.rank_last, f.formulation, f.api_solver, f.online_solver, f.exact_q_gap_last,
          f.exact_agreement_last, f.exact_agreement_visited_last, f.algorithm, f.iterations, f.stop, f.model_size,
          f.diverged_at_step};
}

double number_of(const nlohmann::json& results, const ColumnDoc& field) {
  return results.contains(field.name) && results[field.name].is_number() ? results[field.name].get<double>() : std::nan("");
}

void put_evaluation(nlohmann::json& results, const EvaluationResult& ev) {
  const EvaluationColumns& e = evaluation_columns();
  for (const auto* c : {&e.score, &e.balancing_steps, &e.survived_fraction, &e.goal_fraction})
    results[c->name] = std::get<double>(c->get(ev));
}

nlohmann::json json_of(const std::vector<std::pair<std::string, Cell>>& cells) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, c] : cells) {
    if (std::holds_alternative<long>(c)) out[name] = std::get<long>(c);
    else if (std::holds_alternative<double>(c)) out[name] = std::get<double>(c);
    else if (std::holds_alternative<std::string>(c)) out[name] = std::get<std::string>(c);
    else out[name] = nullptr;
  }
  return out;
}

namespace {
std::string check_results_markdown() {
  const CheckResultFields& c = check_result_fields();
  return table_markdown({"manifest.json: results of the checks",
                         "The check commands' results besides their CSV's fields (check mixing: mixing_fit.csv's fields; "
                         "check capacity: one object per kernel, capacity_fit.csv's row).",
                         {c.rows, c.claims, c.variables, c.r_max, c.discounted_series_finest, c.bellman_residual_slope, c.bellman_residual_slope_ci,
                          c.exact_residuals, c.loss_slope, c.reference_error, c.h_norm2}});
}
}  // namespace

std::string results_markdown() {
  const TimingFields& t = timing_fields();
  return table_markdown({"manifest.json: results", "The headline results of a run; each field only where it applies.", result_field_list()}) +
         table_markdown({"manifest.json: timings", "Where a run's wall time went (excluded from the byte-identical promise).",
                         {t.wall_s, t.sampling_s, t.learning_s, t.kernel_build_s, t.svr_solve_s, t.peak_memory_kb}}) +
         check_results_markdown();
}

}  // namespace apibrm::experiments
