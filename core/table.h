// A result table described once (docs/ARCHITECTURE.md, "Described once"): each column's name, unit,
// meaning and how it is read from one row of the result. The CSV header and rows, the manifest's and
// Python's dicts and REFERENCE's output-file tables are all made from the one Table, so a column is
// named in one place only.
//
//   Table<Rec> t{"iterations.csv", "one row per policy iteration", {
//       {"iteration", "", "the policy iteration k", [](const Rec& r) { return Cell{r.k}; }}, ...}};
//   t.header()  → "iteration,...\n"        t.row(rec) → "3,...\n"
//   t.cells(rec) → {{"iteration", 3}, ...}  t.doc()   → the columns' names, units and meanings
//
// requires: column names unique and non-empty (std::logic_error at construction otherwise).
// ensures:  row(r) has exactly as many cells as header(); an empty cell is "not measured" (a NaN
//           number or an std::monostate), never "nan".
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/text.h"

namespace apibrm {

// One cell: empty (not measured), an integer, a number or a text.
using Cell = std::variant<std::monostate, long, double, std::string>;

// How a number cell is written: 12 significant digits (fmt), the shortest exact text
// (exact_number, for tables read back) or 17 significant digits (data files learned from).
enum class NumberText { g12, exact, g17 };

// A cell as CSV text: integers in decimal, numbers per `numbers` (NaN empty), texts quoted when needed.
std::string cell_text(const Cell& c, NumberText numbers = NumberText::g12);

// What REFERENCE says about a column: its name, unit and meaning. A fact that several result types
// hold (the SVR samples of an iteration record and of an online report, a score) is one ColumnDoc
// bound to each type's getter by `bound`, and the manifest's field of the same fact takes its name.
struct ColumnDoc {
  std::string name, unit, meaning;
};

// What REFERENCE says about a table: its file, when it is written and its columns.
struct TableDoc {
  std::string file, what;
  std::vector<ColumnDoc> columns;
};

template <class Row>
struct Column {
  std::string name, unit, meaning;
  std::function<Cell(const Row&)> get;
};

// The column `doc` read from a Row by get (returning a Cell, a number, an integer or a text).
template <class Row, class Get>
Column<Row> bound(const ColumnDoc& doc, Get get) {
  return {doc.name, doc.unit, doc.meaning, [get](const Row& r) { return Cell{get(r)}; }};
}

template <class Row>
class Table {
 public:
  Table(std::string file, std::string what, std::vector<Column<Row>> columns, NumberText numbers = NumberText::g12)
      : file_(std::move(file)), what_(std::move(what)), columns_(std::move(columns)), numbers_(numbers) {
    for (size_t i = 0; i < columns_.size(); ++i) {
      if (columns_[i].name.empty()) throw std::logic_error(file_ + ": a column without a name");
      for (size_t j = 0; j < i; ++j)
        if (columns_[j].name == columns_[i].name) throw std::logic_error(file_ + ": column " + columns_[i].name + " twice");
    }
  }
  const std::vector<Column<Row>>& columns() const { return columns_; }
  const std::string& file() const { return file_; }

  std::string header() const {
    std::string out;
    for (size_t i = 0; i < columns_.size(); ++i) {
      if (i) out += ',';
      out += columns_[i].name;
    }
    return out + "\n";
  }
  std::string row(const Row& r) const {
    std::string out;
    for (size_t i = 0; i < columns_.size(); ++i) {
      if (i) out += ',';
      out += cell_text(columns_[i].get(r), numbers_);
    }
    return out + "\n";
  }
  std::vector<std::pair<std::string, Cell>> cells(const Row& r) const {
    std::vector<std::pair<std::string, Cell>> out;
    for (const auto& c : columns_) out.emplace_back(c.name, c.get(r));
    return out;
  }
  TableDoc doc() const {
    TableDoc d{file_, what_, {}};
    for (const auto& c : columns_) d.columns.push_back({c.name, c.unit, c.meaning});
    return d;
  }

 private:
  std::string file_, what_;
  std::vector<Column<Row>> columns_;
  NumberText numbers_;
};

// One column per state variable, read by `state` (returning the state vector): the tables whose
// columns depend on the domain. REFERENCE passes kStateNames, whose one placeholder `<state>` stands
// for them.
inline const std::vector<std::string> kStateNames{"<state>"};
template <class Row, class Get>
std::vector<Column<Row>> state_columns(const std::vector<std::string>& names, const std::string& prefix, const std::string& meaning,
                                       Get state) {
  std::vector<Column<Row>> out;
  for (size_t i = 0; i < names.size(); ++i)
    out.push_back({prefix + names[i], "", meaning, [state, i](const Row& r) { return Cell{static_cast<double>(state(r)(static_cast<long>(i)))}; }});
  return out;
}

// a + b + ...: the columns of several parts in order.
template <class Row>
std::vector<Column<Row>> concat_columns(std::vector<std::vector<Column<Row>>> parts) {
  std::vector<Column<Row>> out;
  for (auto& p : parts) out.insert(out.end(), std::make_move_iterator(p.begin()), std::make_move_iterator(p.end()));
  return out;
}

// A Markdown table cell: '|' escaped (every generated table of REFERENCE uses it).
std::string markdown_cell(const std::string& text);

// REFERENCE's table of one output file: "#### `file`", what, then | column | unit | meaning |.
std::string table_markdown(const TableDoc& doc);

}  // namespace apibrm

namespace apibrm {

// A column of a part of the row (say the solver's svr::Info inside a policy iteration's record),
// reached by `part`: one column reused in another table under its own name.
template <class Row, class Part, class Get>
Column<Row> via(const Column<Part>& c, Get part) {
  return {c.name, c.unit, c.meaning, [g = c.get, part](const Row& r) { return g(part(r)); }};
}

}  // namespace apibrm
