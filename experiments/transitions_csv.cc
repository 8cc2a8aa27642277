#include "experiments/transitions_csv.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"
#include "core/rl/result_columns.h"
#include "core/text.h"

namespace apibrm::experiments {

Table<Transition> transitions_table(const std::vector<std::string>& state_names) {
  using T = Transition;
  const ResultDocs& d = result_docs();
  return {"transitions.csv",
          "Offline runs: the data set, one row per transition, numbers with 17 significant digits; "
          "`--set sampling.transitions=PATH` learns from such a file instead of collecting, and reproduces the run that wrote it.",
          concat_columns<T>({state_columns<T>(state_names, "", "a state variable of s_t", [](const T& t) -> const State& { return t.state; }),
                             {bound<T>(d.action, [](const T& t) { return static_cast<long>(t.action); }),
                              bound<T>(d.reward, [](const T& t) { return t.reward; })},
                             state_columns<T>(state_names, "next_", "a state variable of s_{t+1}",
                                              [](const T& t) -> const State& { return t.next_state; }),
                             {bound<T>(d.terminal, [](const T& t) { return t.terminal ? 1L : 0L; }),
                              bound<T>(d.episode, [](const T& t) { return t.episode; }),
                              bound<T>(d.draw, [](const T& t) { return static_cast<long>(t.draw); })}}),
          NumberText::g17};
}

namespace {
std::string header(const Domain& domain) {
  std::string h = transitions_table(domain.state_names()).header();
  h.pop_back();  // the newline
  return h;
}

// The header of files written before the episode and draw columns (still read: episode −1).
std::string header_without_path(const Domain& domain) {
  const std::string h = header(domain);
  const std::string tail = "," + result_docs().episode.name + "," + result_docs().draw.name;
  return h.substr(0, h.size() - tail.size());
}

double cell(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError(where + ": '" + text + "' is not a finite number");
  return v;
}

long integer_cell(const std::string& text, const std::string& where, const std::string& what, long low) {
  const double v = cell(text, where);
  if (v != std::floor(v) || v < static_cast<double>(low) || v > 1e15)
    throw InputError(where + ": " + what + " '" + text + "' is not an integer >= " + std::to_string(low));
  return static_cast<long>(v);
}

// One row: 2d + 3 cells (the old header) or 2d + 5 (with episode and draw).
Transition parse_row(const std::vector<std::string>& cells, const Domain& domain, bool with_path, const std::string& where) {
  const int d = domain.state_dim(), expected = 2 * d + (with_path ? 5 : 3);
  if (static_cast<int>(cells.size()) != expected)
    throw InputError(where + ": has " + std::to_string(cells.size()) + " columns, the header " + std::to_string(expected));
  Transition t;
  t.state.resize(d);
  t.next_state.resize(d);
  for (int i = 0; i < d; ++i) t.state(i) = cell(cells[static_cast<size_t>(i)], where);
  const double a = cell(cells[static_cast<size_t>(d)], where);
  if (a != std::floor(a) || a < 0 || a >= domain.num_actions())
    throw InputError(where + ": action " + cells[static_cast<size_t>(d)] + " is not in 0.." + std::to_string(domain.num_actions() - 1));
  t.action = static_cast<Action>(a);
  t.reward = cell(cells[static_cast<size_t>(d + 1)], where);
  for (int i = 0; i < d; ++i) t.next_state(i) = cell(cells[static_cast<size_t>(d + 2 + i)], where);
  const std::string& term = cells[static_cast<size_t>(2 * d + 2)];
  if (term != "0" && term != "1") throw InputError(where + ": terminal must be 0 or 1, not '" + term + "'");
  t.terminal = term == "1";
  if (with_path) {
    t.episode = integer_cell(cells[static_cast<size_t>(2 * d + 3)], where, result_docs().episode.name, -1);
    t.draw = static_cast<int>(integer_cell(cells[static_cast<size_t>(2 * d + 4)], where, result_docs().draw.name, 0));
  }
  return t;
}
}  // namespace

std::string transitions_csv(const Domain& domain, const Dataset& data) {
  const Table<Transition> table = transitions_table(domain.state_names());
  std::string out = table.header();
  for (const Transition& t : data) out += table.row(t);
  return out;
}

Dataset read_transitions_csv(const std::string& path, const Domain& domain) {
  require_file(path, "sampling.transitions");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (sampling.transitions)");
  std::string line;
  const bool has_header = static_cast<bool>(std::getline(in, line));
  if (!has_header || (line != header(domain) && line != header_without_path(domain)))
    throw InputError(path + ":1: the header must be " + header(domain) + " (a transitions.csv of " + domain.name() + ")");
  const bool with_path = line == header(domain);
  Dataset data;
  for (long n = 2; std::getline(in, line); ++n) {
    if (static_cast<long>(data.size()) >= limits::kMaxSamples)
      throw InputError(path + ":" + std::to_string(n) + ": more than 1e8 transitions (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
    if (!line.empty()) data.push_back(parse_row(split(line, ','), domain, with_path, path + ":" + std::to_string(n)));
  }
  if (data.empty()) throw InputError(path + ": no transitions (sampling.transitions)");
  return data;
}

}  // namespace apibrm::experiments
