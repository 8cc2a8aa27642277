#include "core/table.h"

#include <cmath>
#include <cstdio>

namespace apibrm {

namespace {
std::string number_text(double v, NumberText numbers) {
  if (std::isnan(v)) return "";
  switch (numbers) {
    case NumberText::g12: return fmt(v);
    case NumberText::exact: return exact_number(v);
    case NumberText::g17: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      return buf;
    }
  }
  return fmt(v);
}
}  // namespace

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string cell_text(const Cell& c, NumberText numbers) {
  if (std::holds_alternative<long>(c)) return std::to_string(std::get<long>(c));
  if (std::holds_alternative<double>(c)) return number_text(std::get<double>(c), numbers);
  if (std::holds_alternative<std::string>(c)) return csv_text(std::get<std::string>(c));
  return "";
}

std::string table_markdown(const TableDoc& doc) {
  std::string out = "#### `" + doc.file + "`\n\n" + doc.what + "\n\n| column | unit | meaning |\n|---|---|---|\n";
  for (const ColumnDoc& c : doc.columns)
    out += "| `" + c.name + "` | " + markdown_cell(c.unit) + " | " + markdown_cell(c.meaning) + " |\n";
  return out + "\n";
}

}  // namespace apibrm
