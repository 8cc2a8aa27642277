// The selection of `apibrm sweep` (sweep_table.h): the best cell on the screening seeds, judged on
// seeds that took no part in choosing it.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/text.h"
#include "experiments/sweep_columns.h"
#include "experiments/sweep_table.h"
#include "theory_checks/statistics.h"

namespace apibrm::experiments {

namespace {

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The cell's screening mean of metric when every screening run of the cell finished with it.
double screened_mean(const SweepTables& t, size_t cell, const std::string& metric) {
  size_t planned = 0;
  for (const RunSpec& r : t.runs) planned += r.phase == Phase::screen && r.cell == cell;
  const std::vector<double> v = cell_values(t, Phase::screen, cell, metric);
  return v.size() == planned && planned > 0 ? mean_of(v) : std::nan("");
}

std::string cell_label(const Cell& c) {
  std::string out;
  for (const auto& [key, value] : c.assignment) out += (out.empty() ? "" : " ") + key + "=" + value;
  return out.empty() ? "(the config as given)" : out;
}

std::string interval_text(const theory::Estimate& e) {
  if (e.seeds == 0) return "no finished run";
  std::ostringstream out;
  out << fmt(e.mean);
  if (e.seeds > 1) out << " [" << fmt(e.low) << ", " << fmt(e.high) << "]";
  out << " (" << e.seeds << (e.seeds == 1 ? " seed)" : " seeds)");
  return out.str();
}

}  // namespace

namespace {

// Whether cell a's screening means beat cell b's: the metric, then the tie-breakers in order.
bool better(const SweepTables& t, const Selection& s, size_t a, size_t b) {
  std::vector<std::pair<std::string, bool>> keys = {{s.metric, s.maximize}};
  keys.insert(keys.end(), s.ties.begin(), s.ties.end());
  for (const auto& [metric, maximize] : keys) {
    const double x = screened_mean(t, a, metric), y = screened_mean(t, b, metric);
    if (x == y || (std::isnan(x) && std::isnan(y))) continue;
    if (std::isnan(y)) return true;
    if (std::isnan(x)) return false;
    return maximize ? x > y : x < y;
  }
  return false;
}

}  // namespace

Chosen choose(const SweepTables& t, const Selection& s) {
  Chosen c;
  c.selection = &s;
  for (size_t cell = 0; cell < t.request->cells.size(); ++cell) {
    if (std::isnan(screened_mean(t, cell, s.metric))) continue;
    bool ok = true;
    for (const Constraint& k : s.constraints) ok = ok && k.holds(screened_mean(t, cell, k.metric));
    if (!ok) continue;
    ++c.eligible;
    if (!c.cell || better(t, s, cell, *c.cell)) c.cell = cell;
  }
  if (!c.cell) c.why = "no cell has every screening run finished with " + s.metric + (s.constraints.empty() ? "" : " and its constraints met");
  return c;
}

void judge_sequentially(const SweepTables& t, const theory::SequentialPlan& plan, double threshold, Chosen& c) {
  c.verdict.reset();
  c.not_judged.clear();
  c.threshold = threshold;
  c.looks = static_cast<int>(plan.looks.size());
  c.correction = plan.correction;
  for (size_t i = 0; i < t.runs.size(); ++i)
    if (t.runs[i].phase == Phase::confirm && t.runs[i].cell == *c.cell && did_not_finish(t.records[i].status)) {
      c.not_judged = "the confirmation run of seed " + std::to_string(t.runs[i].seed) + " did not finish: not judged sequentially";
      return;
    }
  try {
    c.verdict = theory::confirm_sequentially(plan, cell_values(t, Phase::confirm, *c.cell, c.selection->metric), threshold);
  } catch (const InputError&) {
    c.not_judged = "a confirmation value of " + c.selection->metric + " lies outside --metric-range: not judged sequentially";
  }
}

std::string selection_csv(const SweepTables& t, const std::vector<Chosen>& chosen) {
  std::string out = selection_table().header();
  for (const Chosen& c : chosen) {
    std::vector<std::pair<std::string, const Constraint*>> rows = {{c.selection->metric, nullptr}};
    for (const Constraint& k : c.selection->constraints) rows.emplace_back(k.metric, &k);
    for (const auto& [metric, constraint] : rows) {
      SelectionRow row{c, constraint, constraint ? constraint->text() : metric, c.cell ? t.request->cells[*c.cell].name : "", {}, {}};
      if (c.cell) {
        row.screen = cell_values(t, Phase::screen, *c.cell, metric);
        row.confirm = theory::estimate_of(cell_values(t, Phase::confirm, *c.cell, metric));
      }
      out += selection_table().row(row);
    }
  }
  return out;
}

// The best screening cells (at most five) in the order of a selection (the last one given: in the
// study, the one with the sparsity constraint), with the means of its metric and constraints.
void best_cells(std::ostringstream& out, const SweepTables& t, const Selection& s) {
  std::vector<size_t> cells;
  for (size_t c = 0; c < t.request->cells.size(); ++c)
    if (!std::isnan(screened_mean(t, c, s.metric))) cells.push_back(c);
  std::stable_sort(cells.begin(), cells.end(), [&](size_t a, size_t b) { return better(t, s, a, b); });
  if (cells.size() < 2) return;
  out << "  best screening cells by " << s.metric << ":\n";
  for (size_t i = 0; i < std::min<size_t>(5, cells.size()); ++i) {
    out << "    " << fmt(screened_mean(t, cells[i], s.metric));
    for (const Constraint& k : s.constraints) out << "  " << k.metric << " " << fmt(screened_mean(t, cells[i], k.metric));
    out << "  " << cell_label(t.request->cells[cells[i]]) << "\n";
  }
}

namespace {

// "against 0.686 (bonferroni over 3 looks): above at look 1, 10 seeds, 0.74 [0.71, 0.77]".
std::string sequential_text(const Chosen& c) {
  std::ostringstream out;
  out << "against " << fmt_printed(c.threshold) << " (" << theory::to_string(c.correction) << " over " << c.looks << " looks): ";
  if (!c.not_judged.empty()) return out.str() + c.not_judged;
  const theory::SequentialVerdict& v = *c.verdict;
  if (v.looks.empty()) return out.str() + "pending, no look made yet";
  const theory::Look& l = v.looks.back();
  const std::string at = "look " + std::to_string(l.look) + ", " + std::to_string(l.seeds) + " seeds, " + fmt_printed(l.mean) + " [" +
                         fmt_printed(l.low) + ", " + fmt_printed(l.high) + "]";
  if (v.decided_at > 0) return out.str() + theory::to_string(v.decision) + " at " + at;
  if (v.pending) return out.str() + "pending after " + at;
  return out.str() + "undecided at the cap, " + at + ": it could detect an effect of " + fmt_printed(v.cap_half_width) +
         "; a Bonferroni-t look would need about " + fmt_printed(v.seeds_needed) + " seeds at this mean and spread";
}

}  // namespace

std::string sweep_report(const SweepTables& t, const std::vector<Chosen>& chosen) {
  std::ostringstream out;
  for (const Phase phase : {Phase::screen, Phase::confirm}) {
    int n = 0, ok = 0, failed = 0, skipped = 0;
    for (size_t i = 0; i < t.runs.size(); ++i)
      if (t.runs[i].phase == phase) {
        ++n;
        ok += t.records[i].status == RunStatus::ok;
        failed += did_not_finish(t.records[i].status);
        skipped += t.records[i].status == RunStatus::skipped;
      }
    const int left = n - ok - failed - skipped;
    if (n > 0)
      out << "  " << (phase == Phase::screen ? "screening" : "confirmation") << ": " << n << " runs, " << ok << " finished, " << failed
          << " failed" << (skipped > 0 ? ", " + std::to_string(skipped) + " skipped (their cell had failed)" : "")
          << (left > 0 ? ", " + std::to_string(left) + " to make" : "") << "\n";
  }
  if (!chosen.empty()) best_cells(out, t, *chosen.back().selection);
  for (const Chosen& c : chosen) {
    const Selection& s = *c.selection;
    out << "  select " << s.metric << (s.maximize ? " (max)" : " (min)");
    for (const auto& [metric, maximize] : s.ties) out << ", ties by " << metric << (maximize ? " (max)" : " (min)");
    for (const Constraint& k : s.constraints) out << ", " << k.text();
    if (!c.cell) {
      out << ": " << c.why << "\n";
      continue;
    }
    const Cell& cell = t.request->cells[*c.cell];
    out << ": " << c.eligible << " of " << t.request->cells.size() << " cells eligible; best " << cell_label(cell) << "\n    " << s.metric
        << ": screening " << fmt(mean_of(cell_values(t, Phase::screen, *c.cell, s.metric))) << ", confirmation "
        << interval_text(theory::estimate_of(cell_values(t, Phase::confirm, *c.cell, s.metric))) << "\n";
    if (c.verdict || !c.not_judged.empty()) out << "    " << sequential_text(c) << "\n";
    for (const Constraint& k : s.constraints)
      out << "    " << k.metric << ": screening " << fmt(mean_of(cell_values(t, Phase::screen, *c.cell, k.metric))) << ", confirmation "
          << interval_text(theory::estimate_of(cell_values(t, Phase::confirm, *c.cell, k.metric))) << "\n";
  }
  return out.str();
}

}  // namespace apibrm::experiments
