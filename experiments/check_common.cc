#include "experiments/check_common.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Cholesky>

#include "core/error.h"
#include "experiments/common.h"
#include "experiments/run_folder.h"

namespace apibrm::experiments {

long parse_integer(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || v != std::floor(v) || !std::isfinite(v))
    throw ConfigError(flag + " " + text + ": must be an integer");
  return static_cast<long>(v);
}

double parse_number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) throw ConfigError(flag + " " + text + ": must be a finite number");
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file (needs a header row and one row per time step)");
  const std::vector<std::string> header = split(line, ',');
  std::vector<size_t> pick;
  if (columns.empty()) {
    for (size_t c = 0; c < header.size(); ++c) pick.push_back(c);
  } else {
    for (const std::string& name : columns) {
      size_t c = 0;
      while (c < header.size() && header[c] != name) ++c;
      if (c == header.size()) throw InputError(file + ": no column '" + name + "' in the header");
      pick.push_back(c);
    }
  }
  std::vector<std::vector<double>> rows;
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    std::vector<double> row;
    for (size_t c : pick) {
      if (c >= cells.size()) throw InputError(file + ":" + std::to_string(lineno) + ": has " + std::to_string(cells.size()) + " columns, the header " + std::to_string(header.size()));
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size() || !std::isfinite(v))
        throw InputError(file + ":" + std::to_string(lineno) + ": column '" + header[c] + "' = '" + cells[c] + "' is not a finite number");
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(file + ": no data rows");
  Matrix m(static_cast<Index>(rows.size()), static_cast<Index>(pick.size()));
  for (size_t t = 0; t < rows.size(); ++t)
    for (size_t c = 0; c < pick.size(); ++c) m(static_cast<Index>(t), static_cast<Index>(c)) = rows[t][c];
  return m;
}

void parse_flags(const std::vector<std::string>& args, const std::string& command,
                 const std::map<std::string, std::function<void(const std::string&)>>& values,
                 const std::map<std::string, std::function<void()>>& switches, std::string* positional) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (auto v = values.find(a); v != values.end()) {
      if (i + 1 >= args.size()) throw ConfigError(a + ": missing value");
      v->second(args[++i]);
    } else if (auto w = switches.find(a); w != switches.end()) {
      w->second();
    } else if (!a.empty() && a[0] == '-') {
      std::string known;
      for (const auto& [k, f] : values) known += (known.empty() ? "" : ", ") + k;
      for (const auto& [k, f] : switches) known += ", " + k;
      throw ConfigError(a + ": unknown option of '" + command + "' (known: " + known + ")");
    } else if (positional && positional->empty()) {
      *positional = a;
    } else {
      throw ConfigError(a + ": unexpected argument of '" + command + "'");
    }
  }
}

std::string csv_number(double v) { return std::isnan(v) ? "" : fmt(v); }

double loglog_slope(const std::vector<double>& n, const std::vector<double>& y, double n0) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    if (n[i] < n0 || !(y[i] > 0)) continue;
    const double x = std::log(n[i]), v = std::log(y[i]);
    sx += x;
    sy += v;
    sxx += x * x;
    sxy += x * v;
    m += 1;
  }
  if (m < 2) return std::nan("");
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
std::string write_check_folder(const std::string& out, const std::string& default_name, bool overwrite,
                               const std::vector<std::pair<std::string, std::string>>& files, nlohmann::json manifest) {
  const std::filesystem::path target =
      out.empty() ? RunFolder::first_free(std::filesystem::path("runs") / default_name) : std::filesystem::path(out);
  nlohmann::json names = nlohmann::json::array();
  std::string listing;
  for (const auto& [name, content] : files) {
    names.push_back(name);
    listing += name + ", ";
  }
  manifest["files"] = names;
  RunFolder folder(target, overwrite);
  for (const auto& [name, content] : files) folder.write(name, content);
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  return target.string() + "/ (" + listing + "manifest.json)";
}

Matrix pair_gram(const Setup& setup, Index num_states, int num_actions) {
  const Index np = num_states * num_actions;
  Matrix K(np, np);
  for (Index s = 0; s < num_states; ++s)
    for (int a = 0; a < num_actions; ++a)
      for (Index t = 0; t < num_states; ++t)
        for (int b = 0; b < num_actions; ++b)
          K(s * num_actions + a, t * num_actions + b) =
              (*setup.kernel)((*setup.map)(setup.domain->state_of_index(s), a), (*setup.map)(setup.domain->state_of_index(t), b));
  return K;
}

double interpolant_norm2(const Setup& setup, const Matrix& q) {
  const Matrix K = pair_gram(setup, q.rows(), static_cast<int>(q.cols()));
  Vector qv(q.size());
  for (Index s = 0; s < q.rows(); ++s)
    for (Index a = 0; a < q.cols(); ++a) qv(s * q.cols() + a) = q(s, a);
  return qv.dot(K.ldlt().solve(qv));
}

}  // namespace apibrm::experiments
