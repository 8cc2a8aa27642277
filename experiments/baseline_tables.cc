#include "experiments/baseline_tables.h"

#include "core/rl/result_columns.h"

namespace apibrm::experiments {

const Table<LspiIteration>& lspi_iterations_table() {
  using R = LspiIteration;
  static const Table<R> t{"iterations.csv (LSPI, LSBRM)",
                          "Offline LSPI and LSBRM runs, one row per policy iteration.",
                          {bound<R>(result_docs().iteration, [](const R& r) { return static_cast<long>(r.iteration); }),
                           {"weight_change", "", "‖w_k − w_{k−1}‖₂", [](const R& r) { return Cell{r.weight_change}; }},
                           {"policy_changes", "", "the transitions whose greedy next action changed with w_k (0 ends the run)",
                            [](const R& r) { return Cell{r.policy_changes}; }}}};
  return t;
}

const ColumnDoc& fqi_nodes_doc() {
  static const ColumnDoc d{"nodes", "", "the nodes of Q_k's ensemble (fqi_model.json: of the final one)"};
  return d;
}

const Table<FqiIteration>& fqi_iterations_table() {
  using R = FqiIteration;
  static const Table<R> t{"iterations.csv (fitted Q iteration)",
                          "Fitted Q iteration runs, one row per iteration.",
                          {bound<R>(result_docs().iteration, [](const R& r) { return static_cast<long>(r.iteration); }),
                           {"max_change", "", "max over the data of |Q_k − Q_{k−1}| at (s_t, a_t)", [](const R& r) { return Cell{r.max_change}; }},
                           bound<R>(fqi_nodes_doc(), [](const R& r) { return r.nodes; })}};
  return t;
}

const Table<BaselineCurveRow>& baseline_curve_table() {
  using R = BaselineCurveRow;
  const ResultDocs& d = result_docs();
  static const Table<R> t{"learning_curve.csv (online LSPI, Q-learning)",
                          "Online baseline runs, one row per report (every K_P steps); score and balancing_steps as in "
                          "API-BRMε's learning_curve.csv.",
                          {bound<R>(d.sim_time_s, [](const R& r) { return r.sim_time_s; }),
                           bound<R>(d.step, [](const R& r) { return r.report.step; }),
                           bound<R>(d.score, [](const R& r) { return r.score; }),
                           bound<R>(d.balancing_steps, [](const R& r) { return r.balancing_steps; }),
                           bound<R>(d.exploration, [](const R& r) { return r.report.exploration; }),
                           bound<R>(d.wall_s, [](const R& r) { return r.report.wall_s; }),
                           bound<R>(d.loss, [](const R& r) { return r.loss; })}};
  return t;
}

}  // namespace apibrm::experiments
