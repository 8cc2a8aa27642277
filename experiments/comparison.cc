#include "experiments/comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "config/baseline_options.h"
#include "config/learner_options.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/baseline_experiment.h"
#include "experiments/baseline_online_experiment.h"
#include "experiments/offline_experiment.h"
#include "experiments/online_experiment.h"
#include "experiments/run_results.h"
#include "theory_checks/statistics.h"

namespace apibrm::experiments {

namespace {

// A seed: decimal digits only, at most 1e9 ("1x", "1.9", "1e3", "-2", "" are not seeds).
std::optional<long> seed_of(const std::string& text) {
  if (text.empty() || text.size() > 10 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const long v = std::stol(text);
  if (v > limits::kMaxInteger) return std::nullopt;
  return v;
}

}  // namespace

std::vector<long> parse_seeds(const std::string& text) {
  const std::string usage = "--seeds " + text + ": must be seeds and ranges like 1-10 or 1,3,5-7 (whole numbers from 0 to 1e9, ranges increasing)";
  std::vector<long> seeds;
  for (const std::string& part : split(text, ',')) {
    const size_t dash = part.find('-');
    const std::optional<long> lo = seed_of(part.substr(0, dash));
    const std::optional<long> hi = dash == std::string::npos ? lo : seed_of(part.substr(dash + 1));
    if (!lo || !hi || *hi < *lo || *hi - *lo > 100000) throw ConfigError(usage);
    for (long s = *lo; s <= *hi; ++s) seeds.push_back(s);
  }
  std::set<long> unique(seeds.begin(), seeds.end());
  if (seeds.empty() || unique.size() != seeds.size()) throw ConfigError("--seeds " + text + ": empty, or a seed twice");
  return seeds;
}

std::vector<Algorithm> parse_algorithms(const std::string& text) {
  std::vector<Algorithm> out;
  for (const std::string& name : split(text, ',')) {
    Algorithm a;
    try {
      a = parse_algorithm(name);
    } catch (const ConfigError&) {
      throw ConfigError("--algorithms " + text + ": unknown algorithm '" + name + "' (api_brm, lspi, lsbrm, fqi_extra_trees, q_learning)");
    }
    if (std::find(out.begin(), out.end(), a) != out.end()) throw ConfigError("--algorithms: " + name + " twice");
    out.push_back(a);
  }
  if (out.empty()) throw ConfigError("--algorithms: name at least one algorithm");
  return out;
}

namespace {

using Row = ComparisonRow;

// The config of one run: the algorithm, the seed, and the method: the config's own for api_brm
// (and for online LSPI on an online config), online for Q-learning, offline otherwise.
Config run_config(const Config& base, Algorithm a, long seed) {
  Config c = base;
  c.set("experiment.algorithm=\"" + to_string(a) + "\"");
  c.set("experiment.seed=" + std::to_string(seed));
  const Method method = experiment_method(base);  // a misspelt method is refused here (ConfigError)
  Method run_method = method;
  if (a == Algorithm::q_learning) run_method = Method::online;
  else if (a != Algorithm::api_brm && !(a == Algorithm::lspi && method == Method::online)) run_method = Method::offline;
  c.set("experiment.method=\"" + to_string(run_method) + "\"");
  algorithm_of(c);  // refuses a combination the algorithm does not run, before any run
  return c;
}

RunOutput run_one(const Config& c) {
  const Algorithm a = algorithm_of(c);
  if (a != Algorithm::api_brm)
    return experiment_method(c) == Method::online ? run_baseline_online_experiment(c) : run_baseline_experiment(c);
  return experiment_method(c) == Method::offline ? run_offline_experiment(c) : run_online_experiment(c);
}

double number(const nlohmann::json& r, const ColumnDoc& field) { return number_of(r, field); }

// The model's size: support vectors for API-BRMε, weights or tree nodes for a baseline.
double model_size(const nlohmann::json& r) {
  const ResultFields& f = result_fields();
  return r.contains(f.model_size.name) ? number(r, f.model_size) : number(r, f.n_support_last);
}

bool finite_run(const nlohmann::json& r) { return r.contains(result_fields().learned_policy.name); }
bool optimal(const nlohmann::json& r) {
  const ResultFields& f = result_fields();
  return r[f.learned_policy.name] == r[f.optimal_policy.name];
}

std::string comparison_csv(const std::vector<Row>& rows) {
  std::string out = comparison_table().header();
  for (const Row& r : rows) out += comparison_table().row(r);
  return out;
}

std::string cell(const std::vector<Row>& rows, Algorithm algorithm, const std::function<double(const Row&)>& f, bool binary) {
  std::vector<double> v;
  for (const Row& r : rows)
    if (r.algorithm == algorithm && !std::isnan(f(r))) v.push_back(f(r));
  return v.empty() ? "-" : theory::estimate_of(v, binary).text();
}

std::string summary_md(const ComparisonRequest& q, const std::vector<Row>& rows, bool finite) {
  std::ostringstream out;
  out << "# Comparison: " << q.config.string("experiment.name") << " (" << q.config.string("domain.name") << "), " << q.seeds.size()
      << " seeds\n\nMeans with 95 % intervals over the seeds (Student t"
      << (finite ? "; the optimal-policy count with Clopper-Pearson" : "") << "). Learning time is wall time.\n\n";
  if (finite) out << "| algorithm | method | optimal policy | loss | learning (s) | model size |\n|---|---|---|---|---|---|\n";
  else out << "| algorithm | method | score | balancing steps | goal fraction | trajectory steps | learning (s) | model size |\n|---|---|---|---|---|---|---|---|\n";
  for (const Algorithm a : q.algorithms) {
    std::string method;
    for (const Row& r : rows)
      if (r.algorithm == a) method = r.method;
    out << "| " << to_string(a) << " | " << method << " | ";
    if (finite) {
      out << cell(rows, a, [](const Row& r) { return optimal(r.results) ? 1.0 : 0.0; }, true) << " | "
          << cell(rows, a, [](const Row& r) { return number(r.results, result_fields().loss); }, false) << " | ";
    } else {
      const ResultFields& f = result_fields();
      for (const ColumnDoc* k : {&f.score, &f.balancing_steps, &f.goal_fraction, &f.trajectory_steps})
        out << cell(rows, a, [k](const Row& r) { return number(r.results, *k); }, false) << " | ";
    }
    out << cell(rows, a, [](const Row& r) { return r.learning_s; }, false) << " | "
        << cell(rows, a, [](const Row& r) { return model_size(r.results); }, false) << " |\n";
  }
  return out.str();
}

// Every algorithm of one seed, in the order of the request: its rows and its files (runs/ and data/).
struct SeedRuns {
  std::vector<Row> rows;
  std::map<std::string, std::string> files;
};

SeedRuns run_seed(const ComparisonRequest& q, long seed, const std::function<void(const std::string&)>& finished) {
  SeedRuns out;
  std::string data;  // the seed's transitions.csv, from its first offline run
  for (const Algorithm a : q.algorithms) {
    const std::string name = to_string(a);
    const Config c = run_config(q.config, a, seed);
    const auto t0 = std::chrono::steady_clock::now();
    RunOutput run = run_one(c);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Row row{a, c.string("experiment.method"), seed, run.results, 0.0};
    const nlohmann::json manifest = nlohmann::json::parse(run.files.at("manifest.json"));
    row.learning_s = manifest["timings"].value(timing_fields().learning_s.name, wall);
    if (run.files.count("transitions.csv")) {
      if (data.empty()) data = run.files.at("transitions.csv");
      else if (data != run.files.at("transitions.csv"))
        throw std::logic_error("compare: " + name + " seed " + std::to_string(seed) + " learned from other data than the first offline run");
    }
    const std::string folder = "runs/" + name + "-seed" + std::to_string(seed) + "/";
    for (auto& [name, content] : run.files) out.files[folder + name] = std::move(content);
    out.rows.push_back(std::move(row));
    finished(name + " seed " + std::to_string(seed) + ", " + fmt(std::round(wall * 100) / 100) + " s");
  }
  if (!data.empty()) out.files["data/seed-" + std::to_string(seed) + ".transitions.csv"] = data;
  return out;
}

}  // namespace

const Table<ComparisonRow>& comparison_table() {
  using R = ComparisonRow;
  const ResultFields& f = result_fields();
  const auto field = [](const ColumnDoc& d) { return bound<R>(d, [d](const R& r) { return number_of(r.results, d); }); };
  static const Table<R> t{
      "comparison.csv",
      "apibrm compare: one row per run (the runs' own folders under runs/ALGORITHM-seedS/).",
      {bound<R>(f.algorithm, [](const R& r) { return std::string(to_string(r.algorithm)); }),
       {"method", "", "the run's experiment.method", [](const R& r) { return Cell{r.method}; }},
       bound<R>(result_docs().seed, [](const R& r) { return r.seed; }),
       field(f.transitions), field(f.score), field(f.balancing_steps), field(f.goal_fraction), field(f.trajectory_steps),
       field(f.loss),
       {"optimal", "", "finite domains: 1 when the learned policy is optimal, else 0",
        [](const R& r) { return finite_run(r.results) ? Cell{optimal(r.results) ? 1L : 0L} : Cell{}; }},
       bound<R>(timing_fields().learning_s, [](const R& r) { return r.learning_s; }),
       bound<R>(f.model_size, [](const R& r) { return model_size(r.results); })}};
  return t;
}

RunOutput run_comparison(const ComparisonRequest& q, const std::function<void(const std::string&)>& progress) {
  if (q.algorithms.empty()) throw ConfigError("--algorithms: name at least one algorithm");
  for (size_t i = 0; i < q.algorithms.size(); ++i) {
    if (std::find(q.algorithms.begin(), q.algorithms.begin() + static_cast<long>(i), q.algorithms[i]) != q.algorithms.begin() + static_cast<long>(i))
      throw ConfigError("--algorithms: " + to_string(q.algorithms[i]) + " twice");
    run_config(q.config, q.algorithms[i], q.seeds.front());  // refuses a combination before any run
  }
  // One slot per seed, run on the --threads threads (a run inside runs on one thread); the slots
  // are merged in seed order, so every file but the learning times is the same on any thread count.
  std::vector<SeedRuns> slots(q.seeds.size());
  std::mutex progress_mutex;
  std::size_t finished = 0;
  const std::size_t total = q.algorithms.size() * q.seeds.size();
  parallel_for(static_cast<long>(q.seeds.size()), [&](long i) {
    slots[static_cast<size_t>(i)] = run_seed(q, q.seeds[static_cast<size_t>(i)], [&](const std::string& what) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress("compare: [" + std::to_string(++finished) + "/" + std::to_string(total) + "] " + what);
    });
  });
  RunOutput out;
  std::vector<Row> rows;
  bool finite = false;
  for (SeedRuns& slot : slots) {
    for (Row& row : slot.rows) {
      finite = finite || finite_run(row.results);
      rows.push_back(std::move(row));
    }
    for (auto& [name, content] : slot.files) out.files[name] = std::move(content);
  }
  out.files["comparison.csv"] = comparison_csv(rows);
  out.summary = summary_md(q, rows, finite);
  out.files["summary.md"] = out.summary;
  std::vector<std::string> names;
  for (const Algorithm a : q.algorithms) names.push_back(to_string(a));
  nlohmann::json results = {{"algorithms", names}, {"seeds", q.seeds}, {"runs", rows.size()}};
  add_manifest(out, q.config, q.seeds.front(), results, nlohmann::json::object());
  return out;
}

}  // namespace apibrm::experiments
