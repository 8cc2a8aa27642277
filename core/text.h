// Text helpers every output writer shares: numbers and texts as CSV cells, comma lists.
#pragma once

#include <string>
#include <vector>

namespace apibrm {

// A number with 12 significant digits (%.12g): the format of every CSV cell.
std::string fmt(double v);
// A number in a summary a person reads: 5 significant digits (%.5g); the files keep fmt's 12.
std::string fmt_printed(double v);
// A CSV cell: fmt(v), or empty for NaN.
std::string csv_number(double v);
// The shortest text that reads back as exactly v (std::to_chars), or empty for NaN: for tables
// that are read back (sweep.csv), so that what is computed from them is what the runs gave.
std::string exact_number(double v);
// requires: nothing (any double, NaN and ±∞ included; any text).
// ensures:  fmt(±∞) is "inf"/"-inf"; csv_number and exact_number give "" for NaN only;
//           split_csv_line(csv_text(s)) == {s}; split never drops an empty item.
// "a,b,,c" → {"a", "b", "", "c"}; a trailing separator gives a trailing empty item.
std::vector<std::string> split(const std::string& text, char sep);
// A text CSV cell (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csv_text(const std::string& s);
// One CSV line into its cells, quoted cells unquoted (the inverse of csv_text).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace apibrm
