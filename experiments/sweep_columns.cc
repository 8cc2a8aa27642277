#include "experiments/sweep_columns.h"

#include <cmath>

#include "core/rl/result_columns.h"
#include "experiments/run_results.h"
#include "theory_checks/check_columns.h"

namespace apibrm::experiments {

namespace {
using Value = apibrm::Cell;  // a table cell (core/table.h); experiments::Cell is a sweep cell

// A value of the grid as shown in the tables: a TOML string without its quotes.
std::string shown(const std::string& toml) {
  if (toml.size() >= 2 && (toml.front() == '"' || toml.front() == '\'') && toml.back() == toml.front())
    return toml.substr(1, toml.size() - 2);
  return toml;
}

// One column per axis key, read from the row's sweep cell.
template <class Row>
std::vector<Column<Row>> axis_columns(const std::vector<std::string>& keys) {
  std::vector<Column<Row>> out;
  for (size_t i = 0; i < keys.size(); ++i)
    out.push_back({keys[i], "", "the cell's value of a --grid axis (one column per axis, in axis order)", [i](const Row& r) { return Value{shown(r.cell.assignment[i].second)}; }});
  return out;
}
}  // namespace

const SweepDocs& sweep_docs() {
  static const SweepDocs d{
      {"phase", "", "screen or confirm (confirmation seeds took no part in choosing the cell)"},
      {"status", "", "the run's status: ok, failed, timeout, skipped or pending"},
      {"error", "", "a failed run's error, its stderr's last line"},
      {"folder", "", "the run's folder under the sweep's --out"},
      result_docs().config_hash,
      {"selection", "", "the --select text"},
      {"role", "", "metric or constraint"},
      {"cell", "", "the chosen cell's name (empty: none eligible)"},
      {"decision", "", "--confirm-looks, the metric's row: above or below --threshold, undecided at the cap, pending (more seeds to run) "
                       "or not judged (sequential_note)"},
      {"decided_at", "", "the look that decided it (1-based; empty when undecided)"},
      {"look_n", "", "the seeds of the last look made"},
      {"look_low", "", "that look's interval of the mean, corrected for the looks (--correction): lower end"},
      {"look_high", "", "its upper end"},
      {"cap_half_width", "", "undecided at the cap: the half-width of its interval, the least effect the cap could detect"},
      {"seeds_needed", "", "undecided at the cap: the seeds a Bonferroni-t decision would need at the observed mean and sd"},
  };
  return d;
}

Table<SweepCsvRow> sweep_csv_table(const std::vector<std::string>& axis_keys, const std::vector<std::string>& result_keys) {
  using R = SweepCsvRow;
  const SweepDocs& d = sweep_docs();
  std::vector<Column<R>> results;
  for (const std::string& k : result_keys)
    results.push_back({k, "", "a field of the runs' manifest results (all of them, sorted; booleans as 0/1)", [k](const R& r) {
                         if (!r.record.results.contains(k)) return Value{};
                         const nlohmann::json& v = r.record.results[k];
                         return v.is_string() ? Value{v.get<std::string>()} : v.is_number() ? Value{v.get<double>()} : Value{};
                       }});
  const TimingFields& t = timing_fields();
  return {"sweep.csv",
          "apibrm sweep: one row per run, screening then confirmation; numbers written exactly (read back on --resume).",
          concat_columns<R>({{bound<R>(d.phase, [](const R& r) { return std::string(to_string(r.spec.phase)); })},
                             axis_columns<R>(axis_keys),
                             {bound<R>(result_docs().seed, [](const R& r) { return r.spec.seed; }),
                              bound<R>(d.status, [](const R& r) { return std::string(to_string(r.record.status)); }),
                              bound<R>(d.error, [](const R& r) { return r.record.error; }),
                              bound<R>(d.folder, [](const R& r) { return r.spec.folder; }),
                              bound<R>(d.config_hash, [](const R& r) { return r.spec.config_hash; })},
                             results,
                             // the timings, in the format of the runs' own tables
                             {{t.wall_s.name, t.wall_s.unit, t.wall_s.meaning, [](const R& r) { return Value{csv_number(r.record.wall_s)}; }},
                              {t.peak_memory_kb.name, t.peak_memory_kb.unit, t.peak_memory_kb.meaning,
                               [](const R& r) { return Value{csv_number(r.record.peak_memory_kb)}; }}}}),
          NumberText::exact};
}

Table<SummaryRow> summary_table(const std::vector<std::string>& axis_keys, const std::vector<std::string>& result_keys) {
  using R = SummaryRow;
  std::vector<Column<R>> stats;
  const std::vector<std::string>& keys = result_keys;
  for (size_t i = 0; i < keys.size(); ++i) {
    const auto est = [i](const R& r) -> const theory::Estimate* { return i < r.estimates.size() && r.estimates[i].seeds > 0 ? &r.estimates[i] : nullptr; };
    stats.push_back({keys[i] + "_mean", "", "the mean over the cell's finished runs of each numeric result", [est](const R& r) {
                       return est(r) ? Value{est(r)->mean} : Value{};
                     }});
    stats.push_back({keys[i] + "_low", "", "its 95 % Student-t interval's lower end (two runs or more)", [est](const R& r) {
                       return est(r) && est(r)->seeds > 1 ? Value{est(r)->low} : Value{};
                     }});
    stats.push_back({keys[i] + "_high", "", "its upper end", [est](const R& r) {
                       return est(r) && est(r)->seeds > 1 ? Value{est(r)->high} : Value{};
                     }});
  }
  return {"summary.csv",
          "apibrm sweep: one row per cell and phase.",
          concat_columns<R>({{bound<R>(sweep_docs().phase, [](const R& r) { return std::string(to_string(r.phase)); })},
                             axis_columns<R>(axis_keys),
                             {{"runs", "", "the cell's runs in this phase", [](const R& r) { return Value{static_cast<long>(r.runs)}; }},
                              {"ok", "", "those that finished", [](const R& r) { return Value{static_cast<long>(r.ok)}; }},
                              {"failed", "", "those that failed or timed out", [](const R& r) { return Value{static_cast<long>(r.failed)}; }}},
                             stats})};
}

namespace {

// A metric row of a selection judged sequentially (or refused for it).
bool sequential(const SelectionRow& r) { return !r.constraint && r.chosen.cell && (r.chosen.verdict || !r.chosen.not_judged.empty()); }

const theory::Look* last_look(const SelectionRow& r) {
  return sequential(r) && r.chosen.verdict && !r.chosen.verdict->looks.empty() ? &r.chosen.verdict->looks.back() : nullptr;
}

bool capped(const SelectionRow& r) {
  return sequential(r) && r.chosen.verdict && r.chosen.verdict->decided_at == 0 && !r.chosen.verdict->pending;
}

}  // namespace

std::string decision_text(const Chosen& c) {
  if (!c.not_judged.empty()) return "not judged";
  if (!c.verdict) return "";
  return c.verdict->pending ? "pending" : theory::to_string(c.verdict->decision);
}

const Table<SelectionRow>& selection_table() {
  using R = SelectionRow;
  const auto chosen = [](const R& r) { return r.chosen.cell.has_value(); };
  static const Table<R> t{
      "selection.csv",
      "apibrm sweep --select: for each selection, its metric and each constraint at the chosen cell; the confirmation "
      "columns are that choice re-run on seeds that took no part in choosing it.",
      {bound<R>(sweep_docs().selection, [](const R& r) { return r.chosen.selection->spec; }),
       bound<R>(sweep_docs().role, [](const R& r) { return std::string(r.constraint ? "constraint" : "metric"); }),
       bound<R>(theory::check_docs().quantity, [](const R& r) { return r.quantity; }),
       bound<R>(sweep_docs().cell, [](const R& r) { return r.cell; }),
       {"eligible_cells", "", "the cells whose screening runs all finished and met the constraints",
        [](const R& r) { return Value{static_cast<long>(r.chosen.eligible)}; }},
       {"screen_n", "", "the chosen cell's screening runs", [chosen](const R& r) { return chosen(r) ? Value{static_cast<long>(r.screen.size())} : Value{}; }},
       {"screen_mean", "", "their mean", [chosen](const R& r) {
          if (!chosen(r) || r.screen.empty()) return Value{};
          double sum = 0.0;
          for (double v : r.screen) sum += v;
          return Value{sum / static_cast<double>(r.screen.size())};
        }},
       {"confirm_n", "", "the chosen cell's confirmation runs", [chosen](const R& r) { return chosen(r) ? Value{static_cast<long>(r.confirm.seeds)} : Value{}; }},
       {"confirm_mean", "", "their mean", [chosen](const R& r) { return chosen(r) && r.confirm.seeds > 0 ? Value{r.confirm.mean} : Value{}; }},
       {"confirm_low", "", "its 95 % Student-t interval (two runs or more)",
        [chosen](const R& r) { return chosen(r) && r.confirm.seeds > 1 ? Value{r.confirm.low} : Value{}; }},
       {"confirm_high", "", "its upper end", [chosen](const R& r) { return chosen(r) && r.confirm.seeds > 1 ? Value{r.confirm.high} : Value{}; }},
       {"confirm_holds", "", "a constraint: 1 when the confirmation mean meets it, else 0",
        [chosen](const R& r) {
          return chosen(r) && r.constraint && r.confirm.seeds > 0 ? Value{r.constraint->holds(r.confirm.mean) ? 1L : 0L} : Value{};
        }},
       bound<R>(sweep_docs().decision, [](const R& r) { return sequential(r) ? Value{decision_text(r.chosen)} : Value{}; }),
       bound<R>(sweep_docs().decided_at, [](const R& r) {
         return sequential(r) && r.chosen.verdict && r.chosen.verdict->decided_at > 0 ? Value{static_cast<long>(r.chosen.verdict->decided_at)} : Value{};
       }),
       bound<R>(sweep_docs().look_n, [](const R& r) { return last_look(r) ? Value{static_cast<long>(last_look(r)->seeds)} : Value{}; }),
       bound<R>(sweep_docs().look_low, [](const R& r) { return last_look(r) ? Value{last_look(r)->low} : Value{}; }),
       bound<R>(sweep_docs().look_high, [](const R& r) { return last_look(r) ? Value{last_look(r)->high} : Value{}; }),
       bound<R>(sweep_docs().cap_half_width, [](const R& r) { return capped(r) ? Value{r.chosen.verdict->cap_half_width} : Value{}; }),
       bound<R>(sweep_docs().seeds_needed, [](const R& r) { return capped(r) ? Value{r.chosen.verdict->seeds_needed} : Value{}; }),
       {"sequential_note", "", "why the metric was not judged sequentially (a confirmation run that did not finish)",
        [](const R& r) { return sequential(r) && !r.chosen.not_judged.empty() ? Value{r.chosen.not_judged} : Value{}; }}}};
  return t;
}

}  // namespace apibrm::experiments
