#include "app/reference.h"

#include <cctype>
#include <sstream>

#include "app/command.h"
#include "claims/ledger.h"
#include "config/keys.h"
#include "core/domains/domain_spec.h"
#include "core/domains/registry.h"
#include "core/table.h"
#include "core/text.h"
#include "experiments/baseline_tables.h"
#include "experiments/comparison.h"
#include "experiments/continuous_tables.h"
#include "experiments/run_results.h"
#include "experiments/run_tables.h"
#include "experiments/sweep_columns.h"
#include "experiments/transitions_csv.h"
#include "theory_checks/bound_table.h"
#include "theory_checks/truth_tables.h"
#include "theory_checks/capacity_tables.h"
#include "theory_checks/concentrability_table.h"
#include "theory_checks/coverage_table.h"
#include "theory_checks/mixing_tables.h"
#include "theory_checks/rate_tables.h"

namespace apibrm::app {

namespace {
std::string short_type(KeyType t) {
  switch (t) {
    case KeyType::boolean: return "boolean";
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::string: return "string";
    case KeyType::list: return "array";
  }
  return "?";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (double d : v) out += (out.size() > 1 ? ", " : "") + fmt(d);
  return out + "]";
}

void domain_section(std::ostringstream& out, const DomainSpec& s) {
  const auto d = make_domain(s.name);
  std::string citation = s.citation;
  if (!citation.empty()) citation[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(citation[0])));
  out << "### `" << s.name << "`\n\n" << citation << ". State (" << joined(d->state_names()) << "); actions "
      << joined(d->action_names()) << "; γ = " << fmt(d->discount()) << (d->tabular() ? "; finite (exact Q* and Q^π)" : "")
      << ".\n\n| parameter | default | unit | meaning |\n|---|---|---|---|\n";
  for (const ParameterSpec& p : s.parameters)
    out << "| `domain." << p.name << "` | " << (p.fallback.empty() ? "–" : "`" + p.fallback + "`") << " | " << p.unit << " | "
        << markdown_cell(p.meaning) << " |\n";
  if (s.outputs) {
    const OutputDefaults& o = *s.outputs;
    out << "\nEvaluation defaults: grid " << numbers(o.evaluation.low) << " .. " << numbers(o.evaluation.high) << " with "
        << numbers(o.evaluation.counts) << " points, " << o.runs << " runs per state, cap " << o.max_steps
        << " steps; slice " << numbers(o.slice.counts) << " points; trajectory from " << numbers(o.trajectory_start) << ", "
        << o.trajectory_steps << " steps.\n";
  }
  out << "\n";
}
}  // namespace

std::string keys_markdown() {
  std::ostringstream out;
  out << "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const std::string section : {"experiment", "domain", "sampling", "kernel", "api", "svr", "online", "evaluation", "output"})
    for (const KeySpec& k : config_keys())
      if (k.key.rfind(section + ".", 0) == 0)
        out << "| `" << k.key << "` | " << short_type(k.type) << " | `" << toml_text(k.fallback) << "` | " << markdown_cell(k.meaning)
            << " |\n";
  out << "| `domain.<parameter>` | | | a parameter of the domain (see Domains) |\n";
  return out.str();
}

std::string domains_markdown() {
  std::ostringstream out;
  for (const DomainSpec& s : domain_specs()) domain_section(out, s);
  return out.str();
}

std::vector<TableDoc> output_table_docs() {
  using namespace experiments;
  return {transitions_table(kStateNames).doc(),
          q_values_table().doc(),
          iterations_table().doc(),
          learning_curve_table().doc(),
          evaluation_table(kStateNames).doc(),
          trials_table(kStateNames).doc(),
          trajectory_table(kStateNames).doc(),
          policy_grid_table(kStateNames).doc(),
          v_grid_table(kStateNames).doc(),
          q_grid_table(kStateNames, kActionNames).doc(),
          simulate_table(kStateNames).doc(),
          lspi_iterations_table().doc(),
          fqi_iterations_table().doc(),
          baseline_curve_table().doc(),
          comparison_table().doc(),
          sweep_csv_table(kAxisKey, kResultField).doc(),
          summary_table(kAxisKey, kResultField).doc(),
          selection_table().doc(),
          theory::mixing_lags_table().doc(),
          theory::mixing_fit_table().doc(),
          theory::calibration_table().doc(),
          theory::coverage_table().doc(),
          theory::replications_table().doc(),
          theory::rate_table().doc(),
          theory::rate_fit_table().doc(),
          theory::rate_local_table().doc(),
          theory::capacity_spectrum_table().doc(),
          theory::capacity_fit_table().doc(),
          theory::concentrability_table().doc(),
          theory::bound_table().doc(),
          theory::truth_beta_table().doc(),
          theory::truth_concentrability_table().doc(),
          theory::truth_q_table(kStateNames).doc(),
          theory::truth_summary_table().doc(),
          theory::truth_floor_table().doc(),
          theory::ledger_table().doc(),
          theory::ledger_readings_doc()};
}

std::string outputs_markdown() {
  std::string out = experiments::results_markdown();
  for (const TableDoc& d : output_table_docs()) out += table_markdown(d);
  return out;
}

std::string reference_markdown() {
  return "## Commands\n\n" + commands_markdown() + "## Configuration keys\n\n" + keys_markdown() + "\n## Domains\n\n" +
         domains_markdown();
}

}  // namespace apibrm::app
