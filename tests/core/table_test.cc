// core/table.h: a table's header and rows come from one list of columns; empty cells for NaN and
// "not measured"; texts quoted only when needed; the number formats; columns reused across tables
// (via, bound, concat_columns) keep their names; state columns follow the domain's names.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/result_columns.h"
#include "core/svr/info_columns.h"
#include "core/table.h"

namespace apibrm {
namespace {

struct Row {
  long k = 0;
  double x = 0.0;
  std::string label;
  Vector s;
};

Table<Row> table(const std::vector<std::string>& names) {
  const ColumnDoc x{"x", "m", "a length"};
  return {"t.csv", "a test table",
          concat_columns<Row>({{{"k", "", "a count", [](const Row& r) { return Cell{r.k}; }}, bound<Row>(x, [](const Row& r) { return r.x; }),
                                {"label", "", "a text", [](const Row& r) { return r.label.empty() ? Cell{} : Cell{r.label}; }}},
                               state_columns<Row>(names, "s_", "a state variable", [](const Row& r) -> const Vector& { return r.s; })})};
}

TEST(Table, HeaderAndRowsFromOneListOfColumns) {
  const Table<Row> t = table({"a", "b"});
  EXPECT_EQ(t.header(), "k,x,label,s_a,s_b\n");
  EXPECT_EQ(t.row({3, 0.5, "plain", Vector::Constant(2, 1.25)}), "3,0.5,plain,1.25,1.25\n");
  EXPECT_EQ(t.row({-1, std::nan(""), "", Vector::Zero(2)}), "-1,,,0,0\n");  // NaN and "not measured": empty, never "nan"
  EXPECT_EQ(t.row({0, 1.0 / 3.0, "a,\"b\"", Vector::Zero(2)}), "0,0.333333333333,\"a,\"\"b\"\"\",0,0\n");
  EXPECT_EQ(t.cells({7, 2.0, "q", Vector::Zero(2)}).size(), 5u);
  EXPECT_EQ(std::get<long>(t.cells({7, 2.0, "q", Vector::Zero(2)})[0].second), 7);
}

TEST(Table, TheDocIsTheColumnsNamesUnitsAndMeanings) {
  const TableDoc d = table(kStateNames).doc();
  ASSERT_EQ(d.columns.size(), 4u);  // kStateNames: one placeholder for the state variables
  EXPECT_EQ(d.columns[1].unit, "m");
  EXPECT_EQ(d.columns[3].name, "s_<state>");
  const std::string md = table_markdown(d);
  EXPECT_NE(md.find("#### `t.csv`"), std::string::npos);
  EXPECT_NE(md.find("| `x` | m | a length |"), std::string::npos);
}

TEST(Table, NumberFormats) {
  EXPECT_EQ(cell_text(Cell{0.1}), "0.1");
  EXPECT_EQ(cell_text(Cell{1.0 / 3.0}, NumberText::exact), "0.3333333333333333");
  EXPECT_EQ(cell_text(Cell{0.1}, NumberText::g17), "0.10000000000000001");
  EXPECT_EQ(cell_text(Cell{std::nan("")}, NumberText::g17), "");
  EXPECT_EQ(cell_text(Cell{}), "");
}

TEST(Table, AColumnNamedTwiceIsABug) {
  const auto c = [](const Row& r) { return Cell{r.k}; };
  EXPECT_THROW((Table<Row>{"t.csv", "", {{"k", "", "", c}, {"k", "", "", c}}}), std::logic_error);
  EXPECT_THROW((Table<Row>{"t.csv", "", {{"", "", "", c}}}), std::logic_error);
}

TEST(Table, SharedColumnsKeepTheirNames) {
  // The solver's Info reached inside a policy iteration's record: the same name and the same value.
  struct Wrap {
    svr::Info info;
  };
  Wrap w;
  w.info.n_margin = 4;
  w.info.n_error = 2;
  const Column<Wrap> c = via<Wrap>(svr::info_columns().n_support, [](const Wrap& x) -> const svr::Info& { return x.info; });
  EXPECT_EQ(c.name, svr::info_columns().n_support.name);
  EXPECT_EQ(std::get<long>(c.get(w)), 6);
  // The score over S₀ and one state's part of it share survived_fraction's name.
  EXPECT_EQ(evaluation_columns().survived_fraction.name, evaluation_columns().state_survived_fraction.name);
  EXPECT_EQ(record_columns().samples.name, result_docs().samples.name);
}

}  // namespace
}  // namespace apibrm
