// Text helpers every output writer shares: numbers as CSV cells, comma lists.
#pragma once

#include <string>
#include <vector>

namespace apibrm {

// A number with 12 significant digits (%.12g): the format of every CSV cell.
std::string fmt(double v);
// A CSV cell: fmt(v), or empty for NaN.
std::string csv_number(double v);
// "a,b,,c" → {"a", "b", "", "c"}; a trailing separator gives a trailing empty item.
std::vector<std::string> split(const std::string& text, char sep);

}  // namespace apibrm
