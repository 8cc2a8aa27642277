#include "experiments/run_tables.h"

#include <cmath>

#include "core/rl/result_columns.h"
#include "core/svr/info_columns.h"

namespace apibrm::experiments {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class Row>
Column<Row> number(const char* name, const char* unit, const char* meaning, double (*get)(const Row&)) {
  return {name, unit, meaning, [get](const Row& r) { return Cell{get(r)}; }};
}
}  // namespace

EvaluationResult unscored() {
  EvaluationResult r;
  r.score = r.mean_steps = r.survived_fraction = r.goal_fraction = kNaN;
  return r;
}

const Table<IterationRow>& iterations_table() {
  using R = IterationRow;
  const auto rec = [](const R& r) -> const PolicyIterationRecord& { return r.record; };
  const auto info = [](const R& r) -> const svr::Info& { return r.record.svr; };
  const auto score = [](const R& r) -> const EvaluationResult& { return r.score; };
  const RecordColumns& k = record_columns();
  const svr::InfoColumns& s = svr::info_columns();
  const EvaluationColumns& e = evaluation_columns();
  static const Table<R> t{
      "iterations.csv",
      "Offline API-BRMε runs, one row per policy iteration (continuous domains: the residual and loss columns empty).",
      {via<R>(k.iteration, rec),
       {"policy_evaluated", "", "the policy π_k evaluated: finite domains its action per state, else greedy(Q̂_{k−1})",
        [](const R& r) { return Cell{r.policy_evaluated}; }},
       via<R>(k.transitions, rec), via<R>(k.samples, rec), via<R>(k.points, rec), via<R>(s.n_support, info),
       via<R>(s.n_margin, info), via<R>(s.n_error, info), via<R>(s.objective, info), via<R>(s.kkt_violation, info),
       via<R>(s.dual_gap, info), via<R>(s.solver_iterations, info), via<R>(s.status, info),
       number<R>("bellman_residual_sup", "", "finite domains: ‖Q̂_k − T^{π_k} Q̂_k‖_∞, exact",
                 [](const R& r) { return r.bellman_residual_sup; }),
       number<R>("loss_greedy", "", "finite domains: max_s V*(s) − V of greedy(Q̂_k), exact", [](const R& r) { return r.loss_greedy; }),
       {"resolved_samples", "", "the samples (re)solved this iteration: all in batch, the changed ones incrementally",
        [](const R& r) { return Cell{static_cast<long>(r.resolved_samples)}; }},
       via<R>(e.score, score), via<R>(e.balancing_steps, score), via<R>(e.survived_fraction, score),
       via<R>(e.goal_fraction, score)}};
  return t;
}

const Table<CurveRow>& learning_curve_table() {
  using R = CurveRow;
  const auto info = [](const R& r) -> const svr::Info& { return r.report.svr; };
  const auto score = [](const R& r) -> const EvaluationResult& { return r.score; };
  const svr::InfoColumns& s = svr::info_columns();
  const EvaluationColumns& e = evaluation_columns();
  const ResultDocs& d = result_docs();
  static const Table<R> t{
      "learning_curve.csv",
      "Online runs, one row per policy refresh (every K_P steps). score: finite domains the exact mean_s V^π(s) of the "
      "refreshed greedy policy on every row; continuous domains the simulated score over S₀ at evaluation points only "
      "(evaluation.every), empty elsewhere. kkt_violation: under online.solver = \"tolerance\" below online.tolerance by "
      "construction.",
      {bound<R>(d.sim_time_s, [](const R& r) { return r.sim_time_s; }),
       bound<R>(d.samples, [](const R& r) { return static_cast<long>(r.report.samples); }),
       via<R>(e.score, score), via<R>(e.balancing_steps, score), via<R>(s.n_support, info),
       {"support_fraction", "", "n_support / samples",
        [](const R& r) {
          const double n = static_cast<double>(r.report.samples);
          return Cell{n > 0 ? static_cast<double>(r.report.svr.n_support()) / n : 0.0};
        }},
       bound<R>(d.wall_s, [](const R& r) { return r.report.wall_s; }),
       bound<R>(d.step, [](const R& r) { return r.report.step; }),
       via<R>(s.n_margin, info), via<R>(s.n_error, info), via<R>(s.kkt_violation, info),
       bound<R>(d.exploration, [](const R& r) { return r.report.exploration; }),
       bound<R>(d.loss, [](const R& r) { return r.loss; }),
       number<R>("exact_q_gap", "", "online.check_exact: max over the samples' points of |Q̂ − Q̂_exact|, the exact solver run on "
                 "the same samples", [](const R& r) { return r.report.exact_q_gap; })}};
  return t;
}

const Table<QValueRow>& q_values_table() {
  using R = QValueRow;
  const ResultDocs& d = result_docs();
  static const Table<R> t{
      "q_values.csv",
      "Finite domains, one row per (state, action) (chain walk: action 0 = L, 1 = R).",
      {bound<R>(d.state, [](const R& r) { return r.state; }), bound<R>(d.action, [](const R& r) { return static_cast<long>(r.action); }),
       number<R>("q_learned", "", "Q̂(s, a)", [](const R& r) { return r.q_learned; }),
       number<R>("q_exact_learned_policy", "", "Q^π̂(s, a) of the learned greedy policy, exact", [](const R& r) { return r.q_exact_learned_policy; }),
       number<R>("q_exact_optimal", "", "Q*(s, a)", [](const R& r) { return r.q_exact_optimal; }),
       {"greedy_learned", "", "π̂(s), the learned greedy action of this row's state", [](const R& r) { return Cell{static_cast<long>(r.greedy_learned)}; }},
       {"greedy_optimal", "", "π*(s)", [](const R& r) { return Cell{static_cast<long>(r.greedy_optimal)}; }}}};
  return t;
}

}  // namespace apibrm::experiments
