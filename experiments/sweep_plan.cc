#include "experiments/sweep_plan.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "config/baseline_options.h"
#include "config/learner_options.h"
#include "config/setup.h"
#include "core/error.h"
#include "experiments/run_checkpoint.h"
#include "core/text.h"

namespace apibrm::experiments {

namespace {

// Splits at the commas outside quotes and brackets, so TOML strings and arrays stay whole.
std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> parts(1);
  int depth = 0;
  char quote = 0;
  for (const char ch : text) {
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      ++depth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    } else if (ch == ',' && depth == 0) {
      parts.emplace_back();
      continue;
    }
    parts.back() += ch;
  }
  return parts;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// A value as a folder-name piece: quotes dropped, anything but [A-Za-z0-9._-] as '_'.
std::string name_piece(const std::string& value) {
  std::string out;
  for (const char ch : value) {
    if (ch == '"' || ch == '\'' || ch == ' ') continue;
    const bool plain = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '_';
    out += plain ? ch : '_';
  }
  return out.empty() ? "_" : out;
}

std::string fnv_hex(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char ch : s) h = (h ^ ch) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string cell_name(const std::vector<std::pair<std::string, std::string>>& assignment) {
  if (assignment.empty()) return "base";
  std::string name;
  for (const auto& [key, value] : assignment) name += (name.empty() ? "" : "+") + key + "=" + name_piece(value);
  // Long names (many axes, long values) keep a readable prefix and a hash of the whole.
  if (name.size() > 150) name = name.substr(0, 120) + "~" + fnv_hex(name);
  return name;
}

}  // namespace

std::vector<std::string> Cell::sets() const {
  std::vector<std::string> out;
  for (const auto& [key, value] : assignment) out.push_back(key + "=" + value);
  return out;
}

GridAxis parse_grid(const std::string& text) {
  const size_t eq = text.find('=');
  GridAxis axis;
  axis.key = trim(text.substr(0, eq));
  if (eq == std::string::npos || axis.key.empty())
    throw ConfigError("--grid " + text + ": must be KEY=V1,V2,... (for example svr.C=1,10,100)");
  for (const std::string& part : split_top_level(text.substr(eq + 1))) {
    const std::string v = trim(part);
    if (v.empty()) throw ConfigError("--grid " + text + ": an empty value (a value with a comma is written in quotes)");
    axis.values.push_back(v);
  }
  std::set<std::string> unique(axis.values.begin(), axis.values.end());
  if (unique.size() != axis.values.size()) throw ConfigError("--grid " + text + ": a value twice");
  return axis;
}

std::vector<Cell> grid_cells(const std::vector<GridAxis>& axes) {
  std::set<std::string> keys;
  for (const GridAxis& a : axes)
    if (!keys.insert(a.key).second) throw ConfigError("--grid " + a.key + ": the key is on two --grid flags");
  std::vector<Cell> cells(1);
  for (const GridAxis& a : axes) {
    std::vector<Cell> next;
    for (const Cell& c : cells)
      for (const std::string& v : a.values) {
        Cell d = c;
        d.assignment.emplace_back(a.key, v);
        next.push_back(d);
      }
    cells = next;
  }
  std::set<std::string> names;
  for (size_t i = 0; i < cells.size(); ++i) {
    cells[i].name = cell_name(cells[i].assignment);
    if (!names.insert(cells[i].name).second) cells[i].name.append("~").append(std::to_string(i + 1));
  }
  return cells;
}

const char* to_string(Phase p) { return p == Phase::screen ? "screen" : "confirm"; }

Config resolved_config(const std::string& config_path, const std::vector<std::string>& sets, long seed) {
  Config c = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const std::string& s : sets) c.set(s);
  c.set("experiment.seed=" + std::to_string(seed));
  return c;
}

Config checked_config(const std::string& config_path, const std::vector<std::string>& sets, long seed) {
  Config c = resolved_config(config_path, sets, seed);
  const Setup setup = make_setup(c);
  const bool finite = setup.domain->tabular().has_value();
  const Method method = experiment_method(c);
  if (algorithm_of(c) == Algorithm::api_brm) {
    // Building the options validates them (ConfigError naming the key).
    if (method == Method::offline) (void)api_options(c, finite);
    else (void)online_options(c, finite);
  }
  (void)checkpoint_settings(c);
  return c;
}

RunSpec make_run(const SweepRequest& q, Phase phase, size_t cell, long seed) {
  RunSpec r;
  r.phase = phase;
  r.cell = cell;
  r.seed = seed;
  r.folder = std::string(to_string(phase)) + "/" + q.cells[cell].name + "/seed-" + std::to_string(seed);
  r.sets = q.base_sets;
  for (const std::string& s : q.cells[cell].sets()) r.sets.push_back(s);
  if (phase == Phase::screen) r.sets.insert(r.sets.end(), q.screen_sets.begin(), q.screen_sets.end());
  r.config_hash = checked_config(q.config_path, r.sets, seed).hash();
  return r;
}

std::vector<RunSpec> screening_runs(const SweepRequest& q) {
  std::vector<RunSpec> runs;
  std::map<std::string, size_t> cell_of_hash;  // of each cell's first seed: equal configs are one cell
  for (size_t c = 0; c < q.cells.size(); ++c)
    for (const long s : q.seeds) {
      runs.push_back(make_run(q, Phase::screen, c, s));
      if (s != q.seeds.front()) continue;
      const auto [it, fresh] = cell_of_hash.emplace(runs.back().config_hash, c);
      if (!fresh)
        throw ConfigError("--grid: cells " + q.cells[it->second].name + " and " + q.cells[c].name +
                          " are the same config (their values parse to the same; give each value once)");
    }
  return runs;
}

bool Constraint::holds(double value) const {
  if (std::isnan(value)) return false;
  if (below) return inclusive ? value <= bound : value < bound;
  return inclusive ? value >= bound : value > bound;
}

std::string Constraint::text() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", bound);
  return metric + (below ? "<" : ">") + (inclusive ? "=" : "") + buf;
}

namespace {

Constraint parse_constraint(const std::string& spec, const std::string& text) {
  const size_t op = text.find_first_of("<>");
  if (op == std::string::npos || op == 0) throw ConfigError("--select " + spec + ": constraint '" + text + "' must be METRIC<BOUND or METRIC>BOUND");
  Constraint c;
  c.metric = trim(text.substr(0, op));
  c.below = text[op] == '<';
  size_t at = op + 1;
  if (at < text.size() && text[at] == '=') {
    c.inclusive = true;
    ++at;
  }
  try {
    size_t used = 0;
    const std::string number = trim(text.substr(at));
    c.bound = std::stod(number, &used);
    if (used != number.size() || !std::isfinite(c.bound)) throw std::invalid_argument(number);
  } catch (const std::exception&) {
    throw ConfigError("--select " + spec + ": constraint '" + text + "' needs a finite number after the operator");
  }
  return c;
}

}  // namespace

namespace {

// "score" or "score:min" → (metric, maximize).
std::pair<std::string, bool> parse_objective(const std::string& spec, std::string text) {
  bool maximize = true;
  const size_t colon = text.find(':');
  if (colon != std::string::npos) {
    const std::string dir = text.substr(colon + 1);
    if (dir != "max" && dir != "min") throw ConfigError("--select " + spec + ": the direction must be :max or :min");
    maximize = dir == "max";
    text = text.substr(0, colon);
  }
  if (text.empty() || text.find_first_of("<>=") != std::string::npos)
    throw ConfigError("--select " + spec + ": must be METRIC[:max|:min][/TIE...][,METRIC<BOUND ...] (for example survived_fraction,support_fraction_last<0.05)");
  return {text, maximize};
}

}  // namespace

Selection parse_selection(const std::string& spec) {
  Selection s;
  s.spec = spec;
  const std::vector<std::string> parts = split_top_level(spec);
  const std::vector<std::string> objectives = split(trim(parts[0]), '/');
  if (objectives.empty()) parse_objective(spec, "");
  for (size_t i = 0; i < objectives.size(); ++i) {
    const auto o = parse_objective(spec, trim(objectives[i]));
    if (i == 0) std::tie(s.metric, s.maximize) = o;
    else s.ties.push_back(o);
  }
  for (size_t i = 1; i < parts.size(); ++i) s.constraints.push_back(parse_constraint(spec, trim(parts[i])));
  return s;
}

}  // namespace apibrm::experiments
